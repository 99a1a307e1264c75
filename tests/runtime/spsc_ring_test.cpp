#include "runtime/spsc_ring.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <thread>

#include "runtime/telemetry_ring.h"

namespace cranelab {
namespace {

TEST(SpscRing, RoundsCapacityUpToAPowerOfTwo) {
  EXPECT_EQ(SpscRing<int>(5).capacity(), 8u);
  EXPECT_EQ(SpscRing<int>(8).capacity(), 8u);
  EXPECT_EQ(SpscRing<int>(1).capacity(), 2u);
}

TEST(SpscRing, PopsInPushOrderAcrossTheWrapAround) {
  SpscRing<int> ring(4);
  int next_out = 0;
  for (int round = 0; round < 5; ++round) {  // 15 values through 4 slots: wraps several times
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(ring.push(round * 3 + i));
    int value = -1;
    for (int i = 0; i < 3; ++i) {
      ASSERT_TRUE(ring.pop(&value));
      EXPECT_EQ(value, next_out++);
    }
  }
  int value = -1;
  EXPECT_FALSE(ring.pop(&value));
  EXPECT_EQ(ring.dropped(), 0u);
}

TEST(SpscRing, CountsDropsWhenFullAndKeepsTheOldest) {
  SpscRing<int> ring(4);
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(ring.push(i));
  EXPECT_FALSE(ring.push(100));
  EXPECT_FALSE(ring.push(101));
  EXPECT_EQ(ring.dropped(), 2u);
  EXPECT_EQ(ring.size(), 4u);
  int out[8] = {};
  ASSERT_EQ(ring.popMany(out, 8), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(out[i], i);  // the refused values never got in
  EXPECT_TRUE(ring.push(5));                         // room again after popping
}

TEST(SpscRing, CarriesTelemetrySamples) {
  TelemetryRing ring(2);
  TelemetrySample in;
  in.t_s = 1.5;
  in.q << 0.1, 0.2, 0.3, 0.4;
  in.fault = FaultCode::kSwingLimit;
  ASSERT_TRUE(ring.push(in));
  TelemetrySample out;
  ASSERT_TRUE(ring.pop(&out));
  EXPECT_EQ(out.t_s, 1.5);
  EXPECT_EQ(out.q, in.q);
  EXPECT_EQ(out.fault, FaultCode::kSwingLimit);
}

// Both threads at full speed through a small ring: the producer retries whenever
// the ring is full, so every value must come out exactly once, in order and whole
// (the payload's two halves are written together), and every refused push must
// have been counted as a drop.
struct Payload {
  std::uint64_t sequence = 0;
  std::uint64_t check = 0;  ///< ~sequence
};

TEST(SpscRing, TwoThreadStressKeepsOrderIntegrityAndTheDropCount) {
  constexpr std::uint64_t kValues = 1'000'000;
  SpscRing<Payload> ring(256);
  std::uint64_t refused = 0;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kValues; ++i) {
      while (!ring.push(Payload{i, ~i})) {
        ++refused;
        std::this_thread::yield();
      }
    }
  });
  std::uint64_t received = 0, out_of_order = 0, torn = 0;
  Payload p;
  while (received < kValues) {
    if (!ring.pop(&p)) {
      std::this_thread::yield();
      continue;
    }
    if (p.sequence != received) ++out_of_order;
    if (p.check != ~p.sequence) ++torn;
    ++received;
  }
  producer.join();
  EXPECT_EQ(out_of_order, 0u);
  EXPECT_EQ(torn, 0u);
  EXPECT_FALSE(ring.pop(&p));  // nothing extra
  EXPECT_EQ(ring.dropped(), refused);
}

}  // namespace
}  // namespace cranelab

// The wait-free latest-value slot between the port thread and the control loop.
#include "serial/latest_value.h"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <thread>

namespace cranelab {
namespace {

TEST(LatestValue, TakesOnlyWhatWasPublishedSince) {
  LatestValue<int> slot;
  EXPECT_FALSE(slot.take());
  EXPECT_EQ(slot.front(), 0);
  slot.back() = 1;
  slot.publish();
  slot.back() = 2;
  slot.publish();  // overwrites 1: only the newest matters
  EXPECT_TRUE(slot.take());
  EXPECT_EQ(slot.front(), 2);
  EXPECT_FALSE(slot.take());
  EXPECT_EQ(slot.front(), 2);
}

// Property: with a writer and a reader racing, the reader never sees a torn value
// and never goes back in time.
TEST(LatestValue, ConcurrentReaderSeesWholeValuesInOrder) {
  using Block = std::array<std::uint64_t, 16>;
  LatestValue<Block> slot;
  constexpr std::uint64_t kValues = 200000;
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (std::uint64_t v = 1; v <= kValues; ++v) {
      slot.back().fill(v);
      slot.publish();
    }
    done = true;
  });
  std::uint64_t last = 0, taken = 0;
  bool torn = false, backwards = false;
  for (;;) {
    const bool finished = done.load();  // read before take(): the last value is not missed
    if (!slot.take()) {
      if (finished) break;
      continue;
    }
    const Block& b = slot.front();
    for (const auto x : b) torn |= x != b[0];
    backwards |= b[0] <= last;
    last = b[0];
    ++taken;
  }
  writer.join();
  EXPECT_FALSE(torn);
  EXPECT_FALSE(backwards);
  EXPECT_GT(taken, 0u);
  EXPECT_EQ(last, kValues) << "the newest value is always delivered";
}

}  // namespace
}  // namespace cranelab

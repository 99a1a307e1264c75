// The paced loop keeps an absolute 1 ms schedule and measures itself.
#include <cmath>

#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "fake_backend.h"
#include "recorder.h"
#include "runtime/control_loop.h"
#include "runtime/realtime_clock.h"

namespace cranelab {
namespace {

TEST(LoopTiming, RunsOnAnAbsoluteOneMillisecondSchedule) {
  test::FakeBackend backend;
  LoopConfig config;  // kRealTime, 1 ms
  config.max_steps = 400;
  ControlLoop loop(backend, config);
  const std::int64_t begin_ns = monotonicNowNs();
  ASSERT_TRUE(loop.launch().ok());
  loop.waitUntilFinished();
  const double elapsed_s = (monotonicNowNs() - begin_ns) * 1e-9;
  const LoopStatus status = loop.status();
  ASSERT_EQ(status.steps, 400u);
  // Loop time is the schedule's: step k at k ms plus any skipped periods, and the
  // wall clock agrees with it (no drift from sleeping "1 ms after the last wake-up").
  // (The last step's own overrun may be counted without a step after it: hence <=.)
  EXPECT_NEAR(status.t_s * 1000, std::round(status.t_s * 1000), 1e-6);  // on the 1 ms grid
  EXPECT_GE(status.t_s, 0.399 - 1e-9);
  EXPECT_LE(status.t_s, 0.399 + status.skipped_periods * 0.001 + 1e-9);
  EXPECT_GE(elapsed_s, status.t_s);        // never ahead of the schedule
  EXPECT_LT(elapsed_s, status.t_s + 0.5);  // nor lagging it (overruns skip ahead)
  EXPECT_EQ(status.period.count, 399u);
  // Re-basing on the wake-up ("sleep 1 ms after waking") would add the wake-up latency
  // (>= the 50 us default timer slack) to every period; the absolute schedule does not.
  EXPECT_NEAR(status.period.p50_us, 1000.0, 15.0);
  EXPECT_GE(status.period.max_us, status.period.p99_us);
  EXPECT_GT(status.execution.count, 0u);
  EXPECT_LT(status.execution.p50_us, 500.0);
  EXPECT_GT(status.thread_cpu_s, 0.0);
  EXPECT_FALSE(status.worker_running);
}

TEST(LoopTiming, StatusAndTelemetryAreReadableWhileItRuns) {
  test::FakeBackend backend;
  LoopConfig config;
  config.telemetry_capacity = 64;
  ControlLoop loop(backend, config);
  ASSERT_TRUE(loop.launch().ok());
  loop.start();
  std::uint64_t popped = 0, last_step = 0;
  bool increasing = true;
  TelemetrySample sample;
  for (int i = 0; i < 30; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    while (loop.telemetry().pop(&sample)) {
      if (popped > 0 && sample.step <= last_step) increasing = false;
      last_step = sample.step;
      ++popped;
    }
    ASSERT_TRUE(loop.status().worker_running);
  }
  const LoopStatus running = loop.status();
  loop.shutdown();
  while (loop.telemetry().pop(&sample)) ++popped;
  const LoopStatus ended = loop.status();
  EXPECT_TRUE(increasing);
  EXPECT_EQ(running.state, LoopState::kRunning);
  EXPECT_GT(running.steps, 20u);  // ~150 expected; fewer when the VM host stalls us
  // Every step's sample was either received, in order, or counted as dropped.
  EXPECT_EQ(popped + ended.telemetry_dropped, ended.steps);
  EXPECT_FALSE(loop.status().worker_running);
  EXPECT_FALSE(backend.active);  // shutdown turned the drives off
}

TEST(LoopTiming, ClearStatisticsStartsTheHistogramsAfresh) {
  test::FakeBackend backend;
  LoopConfig config;
  config.timing = LoopTiming::kFreeRun;
  config.max_steps = 1000;
  ControlLoop loop(backend, config);
  backend.on_read = [&](std::uint64_t index) {
    if (index == 900) loop.clearStatistics();
  };
  ASSERT_TRUE(loop.launch().ok());
  loop.waitUntilFinished();
  EXPECT_EQ(loop.status().period.count, 100u);  // steps 900 .. 999
}

TEST(LoopTiming, AFreeRunThatWaitsForTheConsumerDropsNoSample) {
  // A slow consumer (a recorder writing to disk) against a loop far faster than it:
  // with free_run_waits_for_telemetry every step arrives, in order.
  test::FakeBackend backend;
  LoopConfig config = test::freeRun(20000);
  config.telemetry_capacity = 256;
  config.free_run_waits_for_telemetry = true;
  ControlLoop loop(backend, config);
  ASSERT_TRUE(loop.launch().ok());
  std::vector<std::uint64_t> steps;
  TelemetrySample batch[64];
  while (loop.status().worker_running || loop.telemetry().size() > 0) {
    const std::size_t n = loop.telemetry().popMany(batch, 64);
    for (std::size_t i = 0; i < n; ++i) steps.push_back(batch[i].step);
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  loop.waitUntilFinished();
  EXPECT_EQ(loop.status().telemetry_dropped, 0u);
  ASSERT_EQ(steps.size(), 20000u);
  for (std::size_t k = 0; k < steps.size(); ++k) ASSERT_EQ(steps[k], k);
}

TEST(LoopTiming, AFreeRunThatWaitsEndsOnShutdownEvenWithoutAConsumer) {
  test::FakeBackend backend;
  LoopConfig config = test::freeRun(0);  // until shutdown
  config.telemetry_capacity = 64;
  config.free_run_waits_for_telemetry = true;
  ControlLoop loop(backend, config);
  ASSERT_TRUE(loop.launch().ok());
  while (loop.telemetry().size() < 64) std::this_thread::yield();  // full, nobody drains
  loop.shutdown();                                                 // must not hang in the wait
  EXPECT_FALSE(loop.status().worker_running);
  EXPECT_LE(loop.status().steps, 66u);
}

}  // namespace
}  // namespace cranelab

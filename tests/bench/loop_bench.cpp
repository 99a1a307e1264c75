// Timing of the control loop driving the simulated crane at real time.
//
//   loop_bench [--seconds N] [--priority P]
//
// Runs the paper's manoeuvre (ISMC, 0.3 m / 135 deg) for N seconds of wall time
// (default 60) on the 1 ms absolute schedule, drains the telemetry ring from this thread every
// 20 ms as a real consumer would, and prints the period p50/p99/max, the overruns
// and the loop thread's CPU time as a percentage of one core. --priority P asks for
// SCHED_FIFO priority P for the loop thread (needs CAP_SYS_NICE).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "bench_options.h"
#include "runtime/control_loop.h"
#include "runtime/realtime_clock.h"
#include "sim/simulator_backend.h"

namespace {

using cranelab::bench::TimingOptions;

void printSummary(const char* what, const cranelab::DurationSummary& d) {
  std::printf("%-10s p50 %7.1f us   p99 %7.1f us   max %8.1f us   mean %7.1f us   (n = %llu)\n",
              what, d.p50_us, d.p99_us, d.max_us, d.mean_us,
              static_cast<unsigned long long>(d.count));
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cranelab;
  TimingOptions options{60.0, 0};
  if (!cranelab::bench::parseTimingOptions(argc, argv, &options)) {
    std::fprintf(stderr, "usage: %s [--seconds N] [--priority P]\n", argv[0]);
    return 2;
  }
  SimulatorBackend sim(SimulatorConfig{});
  LoopConfig config;  // kRealTime, 1 ms
  config.realtime_priority = options.priority;
  ControlLoop loop(sim, config);
  loop.start();
  const std::int64_t begin_ns = monotonicNowNs();
  if (HwResult r = loop.launch(); !r.ok()) {
    std::fprintf(stderr, "launch failed: %s\n", r.reason.c_str());
    return 1;
  }
  std::uint64_t received = 0;
  TelemetrySample batch[256];
  // Loop time follows the wall clock (overruns skip ahead), so it tells when N s are up.
  while (loop.status().t_s < options.seconds - config.period_s) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    while (const std::size_t n = loop.telemetry().popMany(batch, 256)) received += n;
  }
  loop.shutdown();
  while (const std::size_t n = loop.telemetry().popMany(batch, 256)) received += n;
  const double wall_s = (monotonicNowNs() - begin_ns) * 1e-9;
  const LoopStatus status = loop.status();
  const CraneState& x = sim.trueState();

  std::printf("loop_bench: %llu steps of %.0f us in %.3f s wall, SCHED_FIFO %s\n",
              static_cast<unsigned long long>(status.steps), config.period_s * 1e6, wall_s,
              status.realtime_priority ? "granted" : "not used");
  printSummary("period", status.period);
  printSummary("execution", status.execution);
  std::printf("overruns %llu (skipped periods %llu), telemetry received %llu, dropped %llu\n",
              static_cast<unsigned long long>(status.overruns),
              static_cast<unsigned long long>(status.skipped_periods),
              static_cast<unsigned long long>(received),
              static_cast<unsigned long long>(status.telemetry_dropped));
  std::printf("loop thread CPU %.3f s = %.2f %% of one core\n", status.thread_cpu_s,
              100.0 * status.thread_cpu_s / wall_s);
  std::printf("final state %s, fault: %s; x = %.4f m, theta = %.3f deg\n",
              loopStateName(status.state), faultMessage(status.fault), x.q[kX],
              x.q[kTheta] * 180.0 / M_PI);
  return status.fault == FaultCode::kNone ? 0 : 1;
}

// How much of each CPU this machine really gives a real-time thread: the floor under the
// control loop's timing figures.
//
//   cpu_availability_bench [--seconds N] [--priority P]
//
// For each CPU in turn, a thread pinned to it (SCHED_FIFO priority P, default 50, when
// granted) spins for N seconds (default 10) reading the monotonic clock and never
// sleeps. A gap between two consecutive reads is time the thread did not run: an
// interrupt, or, on a virtual machine, the virtual CPU being descheduled by the host.
// Per 1 ms window (one control period) it keeps the longest gap, and prints their
// p50/p99/max and the share of windows with a gap over 50 us, next to the steal time
// the kernel counted. A 1 kHz loop cannot have a period error p99 below this p99, nor a
// period max below this max, whatever its own code does.
#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "bench_options.h"

namespace {

using cranelab::bench::TimingOptions;

double nowUs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

/// Steal time of one CPU from /proc/stat, in clock ticks (the 8th value), or -1.
long long stealTicks(int cpu) {
  std::ifstream stat("/proc/stat");
  const std::string name = "cpu" + std::to_string(cpu);
  std::string label;
  while (stat >> label) {
    if (label == name) {
      long long v[8] = {};
      for (long long& x : v) stat >> x;
      return v[7];
    }
    stat.ignore(1 << 16, '\n');
  }
  return -1;
}

struct Result {
  std::vector<double> worst_gap_us;  ///< per 1 ms window, sorted
  bool fifo = false;
};

/// Spins on the calling thread; returns the longest clock gap of every 1 ms window.
Result spin(double seconds) {
  Result r;
  r.worst_gap_us.reserve(static_cast<std::size_t>(seconds * 1000) + 1);
  const double start = nowUs(), end = start + seconds * 1e6;
  double last = start, window_start = start, worst = 0.0;
  for (double now = start; now < end; now = nowUs()) {
    worst = std::max(worst, now - last);
    last = now;
    if (now - window_start >= 1000.0) {
      r.worst_gap_us.push_back(worst);
      worst = 0.0;
      window_start = now;
    }
  }
  std::sort(r.worst_gap_us.begin(), r.worst_gap_us.end());
  return r;
}

Result measureCpu(int cpu, const TimingOptions& options) {
  Result r;
  std::thread worker([&] {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    pthread_setaffinity_np(pthread_self(), sizeof set, &set);
    sched_param param{};
    param.sched_priority = options.priority;
    const bool fifo =
        options.priority > 0 && pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) == 0;
    r = spin(options.seconds);
    r.fifo = fifo;
  });
  worker.join();
  return r;
}

void report(int cpu, const Result& r, long long steal_ticks, double seconds) {
  const std::vector<double>& g = r.worst_gap_us;
  if (g.empty()) return;
  auto quantile = [&](double q) { return g[static_cast<std::size_t>(q * (g.size() - 1))]; };
  const auto over_50 = std::count_if(g.begin(), g.end(), [](double us) { return us > 50.0; });
  const double steal_s = steal_ticks >= 0 ? steal_ticks / double(sysconf(_SC_CLK_TCK)) : -1;
  std::printf(
      "cpu %d (%s): longest gap per 1 ms window p50 %6.1f us  p99 %8.1f us  max %9.1f us;"
      " windows over 50 us %5.2f %%; steal %.2f s of %.1f s\n",
      cpu, r.fifo ? "SCHED_FIFO" : "SCHED_OTHER", quantile(0.5), quantile(0.99), g.back(),
      100.0 * over_50 / g.size(), steal_s, seconds);
}

}  // namespace

int main(int argc, char** argv) {
  TimingOptions options{10.0, 50};
  if (!cranelab::bench::parseTimingOptions(argc, argv, &options)) {
    std::fprintf(stderr, "usage: %s [--seconds N] [--priority P (0..99, 0 = SCHED_OTHER)]\n",
                 argv[0]);
    return 2;
  }
  const int cpus = static_cast<int>(std::thread::hardware_concurrency());
  for (int cpu = 0; cpu < cpus; ++cpu) {
    const long long steal_before = stealTicks(cpu);
    const Result r = measureCpu(cpu, options);
    const long long steal_after = stealTicks(cpu);
    report(cpu, r, steal_before >= 0 ? steal_after - steal_before : -1, options.seconds);
  }
  return 0;
}

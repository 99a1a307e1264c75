#pragma once
// The command line shared by the timing harnesses: --seconds N --priority P.
#include <cstdlib>
#include <cstring>

namespace cranelab::bench {

struct TimingOptions {
  double seconds = 60.0;
  int priority = 0;  ///< SCHED_FIFO priority, 0 = SCHED_OTHER
};

/// Fills `options` from argv; false on an unknown flag, a missing value, seconds <= 0 or a
/// priority outside 0..99.
inline bool parseTimingOptions(int argc, char** argv, TimingOptions* options) {
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (std::strcmp(argv[i], "--seconds") == 0 && has_value) {
      options->seconds = std::atof(argv[++i]);
    } else if (std::strcmp(argv[i], "--priority") == 0 && has_value) {
      options->priority = std::atoi(argv[++i]);
    } else {
      return false;
    }
  }
  return options->seconds > 0.0 && options->priority >= 0 && options->priority <= 99;
}

}  // namespace cranelab::bench

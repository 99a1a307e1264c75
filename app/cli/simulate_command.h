#pragma once
// `cranelab simulate`: the headless closed-loop simulation of the paper's study.
// Exit status: 0 completed, 2 bad input or a failed write (--out, --metrics), 3 the run
// stopped early (CSV kept up to the stop).
#include <ostream>
#include <string>
#include <vector>

#include "sim/closed_loop_simulation.h"

namespace cranelab::cli {

struct SimulateOptions {
  SimulationConfig sim;
  std::string out_csv;       ///< empty: no trajectory file
  std::string metrics_json;  ///< empty: no metrics file
  bool help = false;
};

/// Parses the arguments after "simulate" and loads --gains/--params; throws UsageError.
SimulateOptions parseSimulateOptions(const std::vector<std::string>& args);
std::string simulateUsage();
int runSimulate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace cranelab::cli

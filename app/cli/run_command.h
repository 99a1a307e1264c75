#pragma once
// `cranelab run`: the real-time loop, headless, against the simulator or a serial device.
// Exit status: 0 done, 2 bad arguments, 4 the run ended in a fault (reason on stderr).
// SIGINT and SIGTERM stop it safely (duty ramped to zero, drives off).
#include <ostream>
#include <string>
#include <vector>

namespace cranelab::cli {

int runRealTime(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
/// `cranelab simulate --experiment`: the same loop and simulated crane as `run --backend
/// sim`, free-running (every step recorded); `run_args` are run's options (the caller maps
/// simulate's), messages say "cranelab simulate". The same exit statuses as run.
int runOfflineExperiment(const std::vector<std::string>& run_args, std::ostream& out,
                         std::ostream& err);

}  // namespace cranelab::cli

#pragma once
// The one-screen summary that `cranelab simulate` prints on stdout.
#include <ostream>

#include "analysis/metrics.h"
#include "control/stability.h"

namespace cranelab::cli {

void printSummary(std::ostream& out, const SimulationConfig& c, const SimulationOutcome& o,
                  const MoveMetrics& m, const StabilityReport& r);

}  // namespace cranelab::cli

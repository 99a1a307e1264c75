#pragma once
// The figures of a recorded run (a loop recording or a simulation CSV, read back as
// telemetry samples) over a window of its rows: the move from where the crane was at the
// window's start to where the reference ends in it, measured as the comparison measures an
// offline run (figuresOf, comparison.h). The Runs panel of a replay shows these per run.
#include <span>
#include <string>

#include "analysis/comparison.h"
#include "runtime/telemetry_ring.h"

namespace cranelab {

struct RecordedFigures {
  bool valid = false;
  std::string why;  ///< when not valid: what the window lacks
  RunFigures figures;
  Vec2 start = Vec2::Zero();            ///< [x m, theta rad] at the window's first row
  Vec2 target = Vec2::Zero();           ///< the reference at its last row
  double from_t_s = 0.0, to_t_s = 0.0;  ///< the window's first and last rows
  std::size_t rows = 0;
  bool held_rows = false;  ///< some rows were not measured (fresh = 0): said, not hidden
};

/// The rows with from_t_s <= t <= to_t_s. Not valid when the window has fewer than two rows
/// or the rows have no reference (NaN: a file without x_ref and no side file to say the
/// set-point).
RecordedFigures recordedFigures(std::span<const TelemetrySample> samples, double from_t_s,
                                double to_t_s);

}  // namespace cranelab

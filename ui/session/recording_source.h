#pragma once
// Opening a recording for replay: what the GUI gets from a file (ui/ reads no files; app/
// implements this with app/recording/recording_file.h). A recording of the loop or a
// `cranelab simulate --out` CSV; older recordings without some columns still open.
#include <string>
#include <utility>
#include <vector>

#include "analysis/run_events.h"
#include "control/controller_registry.h"
#include "runtime/telemetry_ring.h"

namespace cranelab::ui {

/// Runs overlaid on a replayed one at most (six runs in all).
inline constexpr int kMaxOverlayRuns = 5;

struct ReplayRun {
  std::string path;
  std::string title;    ///< "run-20261216-032106-simulator.csv"
  std::string summary;  ///< one line: controller, backend, start, duration, experiment
  /// Every row as a sample (q, qd, force, duty, reference, diagnostics; fresh, fault and
  /// controller where the file has them; the state inferred: a latched fault, else running
  /// while a duty is applied, else idle), in file order.
  std::vector<TelemetrySample> samples;
  /// The side file's experiment and step events (start and end), in file order.
  std::vector<RunEvent> events;
  /// The controller settings in force, from the side file: the run's `parameters` at the
  /// first row's time, then every `parameters` event (a knob step), in time order. Empty
  /// when the side file says nothing (then the panel's values stand in).
  std::vector<std::pair<double, ControllerSettings>> settings;
  std::vector<std::string> warnings;  ///< what was read but looked wrong
  /// Where runs are aligned for an overlay: the experiment's start when the side file has
  /// one, else the first row's time.
  double align_t_s = 0.0;
  bool aligned_at_experiment = false;
};

class RecordingSource {
 public:
  virtual ~RecordingSource() = default;
  /// False with the reason (naming the file, line and column) when it cannot be replayed.
  virtual bool open(const std::string& csv_path, ReplayRun* out, std::string* error) = 0;
};

}  // namespace cranelab::ui

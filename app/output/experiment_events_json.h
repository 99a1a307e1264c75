#pragma once
// An experiment in a recording's side file (docs/experiments.md, "Events"): what ran, and
// every step's start and end as an entry of "events":
//   {"event": "step_start", "t": 1.234, "step": 3, "kind": "move", "repetition": 0}
//   {"event": "step_end", "t": 4.5, "step": 3, "kind": "move", "repetition": 0,
//    "outcome": "done"}            (or "timeout", "aborted"; "label" for a mark)
//   {"event": "experiment_start", "t": 0.001, "kind": "experiment"}
//   {"event": "experiment_end", "t": 9.87, "kind": "experiment", "outcome": "done"}
// t is the loop's time in s, the same clock as the CSV's t column.
#include <QJsonObject>

#include "experiment/experiment_sequencer.h"

namespace cranelab::output {

QJsonObject experimentEventToJson(const ExperimentEvent& e);
/// "name", "file", "version" and "steps" (unrolled) of the experiment a run executes.
QJsonObject experimentToJson(const Experiment& e);

}  // namespace cranelab::output

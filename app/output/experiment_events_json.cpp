#include "output/experiment_events_json.h"

namespace cranelab::output {

QJsonObject experimentEventToJson(const ExperimentEvent& e) {
  const bool start = e.phase == ExperimentEvent::Phase::kStart;
  if (e.wholeExperiment()) {
    QJsonObject o{{"event", start ? "experiment_start" : "experiment_end"},
                  {"t", e.t_s},
                  {"kind", "experiment"}};
    if (!start) o["outcome"] = eventOutcomeName(e.outcome);
    return o;
  }
  QJsonObject o{{"event", start ? "step_start" : "step_end"},
                {"t", e.t_s},
                {"step", e.file_step},
                {"kind", stepKindName(e.kind)},
                {"repetition", e.repetition}};
  if (!start) o["outcome"] = eventOutcomeName(e.outcome);
  if (e.kind == StepKind::kMark) o["label"] = QString::fromUtf8(e.label.data());
  return o;
}

QJsonObject experimentToJson(const Experiment& e) {
  return {{"name", QString::fromStdString(e.name)},
          {"file", QString::fromStdString(e.path)},
          {"version", e.version},
          {"steps", static_cast<int>(e.steps.size())}};
}

}  // namespace cranelab::output

#include "analysis/run_events.h"

#include <map>
#include <utility>

namespace cranelab {

Alignment Alignment::stepStart(int step, int repetition, int occurrence, std::string step_kind,
                               std::string label) {
  Alignment a = atKind(Kind::kStepStart);
  a.step = step;
  a.repetition = repetition;
  a.occurrence = occurrence;
  a.step_kind = std::move(step_kind);
  a.label = std::move(label);
  return a;
}

std::string Alignment::describe() const {
  switch (kind) {
    case Kind::kFirstRow:
      return "the first rows";
    case Kind::kExperimentStart:
      return "the experiment's start";
    case Kind::kStepStart:
      break;
  }
  std::string d = "step " + std::to_string(step) + " (" + step_kind;
  if (!label.empty()) d += " " + label;
  d += ") start";
  if (repetition > 0 || occurrence > 0) d += ", pass " + std::to_string(repetition + 1);
  if (occurrence > 0) d += ", time " + std::to_string(occurrence + 1);
  return d;
}

namespace {

/// Calls f(event, occurrence) for every step start, counting the starts of each
/// (step, repetition) pair in time order.
template <typename F>
void forEachStepStart(std::span<const RunEvent> events, F&& f) {
  std::map<std::pair<int, int>, int> seen;
  for (const RunEvent& e : events)
    if (e.event == "step_start") f(e, seen[{e.step, e.repetition}]++);
}

}  // namespace

std::vector<Alignment> alignmentsOf(std::span<const RunEvent> events) {
  std::vector<Alignment> list{Alignment{}};
  for (const RunEvent& e : events)
    if (e.event == "experiment_start") {
      list.push_back(Alignment::experimentStart());
      break;
    }
  forEachStepStart(events, [&](const RunEvent& e, int occurrence) {
    list.push_back(Alignment::stepStart(e.step, e.repetition, occurrence, e.kind, e.label));
  });
  return list;
}

std::optional<double> alignmentTime(const Alignment& a, std::span<const RunEvent> events,
                                    double first_row_t_s) {
  if (a.kind == Alignment::Kind::kFirstRow) return first_row_t_s;
  if (a.kind == Alignment::Kind::kExperimentStart) {
    for (const RunEvent& e : events)
      if (e.event == "experiment_start") return e.t_s;
    return std::nullopt;
  }
  std::optional<double> found;
  forEachStepStart(events, [&](const RunEvent& e, int occurrence) {
    if (!found && e.step == a.step && e.repetition == a.repetition && occurrence == a.occurrence)
      found = e.t_s;
  });
  return found;
}

std::optional<double> nextMoveStart(std::span<const RunEvent> events, double t_s) {
  for (const RunEvent& e : events)
    if (e.event == "step_start" && e.kind == "move" && e.t_s > t_s) return e.t_s;
  return std::nullopt;
}

}  // namespace cranelab

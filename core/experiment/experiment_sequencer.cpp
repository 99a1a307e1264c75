#include "experiment/experiment_sequencer.h"

#include <cmath>

namespace cranelab {

const char* eventOutcomeName(ExperimentEvent::Outcome outcome) {
  switch (outcome) {
    case ExperimentEvent::Outcome::kDone:
      return "done";
    case ExperimentEvent::Outcome::kTimeout:
      return "timeout";
    case ExperimentEvent::Outcome::kAborted:
      return "aborted";
  }
  return "done";
}

ExperimentSequencer::ExperimentSequencer(Experiment plan, std::size_t event_capacity)
    : plan_(std::move(plan)),
      events_(event_capacity > 0 ? event_capacity : 2 * plan_.steps.size() + 2) {}

void ExperimentSequencer::step(double t_s, const CraneState& x, ExperimentTarget& target) {
  if (finished()) return;
  if (!started()) {
    started_.store(true, std::memory_order_release);
    publish(-1, ExperimentEvent::Phase::kStart, ExperimentEvent::Outcome::kDone, t_s);
  } else {
    ExperimentEvent::Outcome outcome = ExperimentEvent::Outcome::kDone;
    if (!ended(t_s, x, target, &outcome)) return;
    publish(currentIndex(), ExperimentEvent::Phase::kEnd, outcome, t_s);
    const bool stop = outcome == ExperimentEvent::Outcome::kTimeout &&
                      plan_.steps[static_cast<std::size_t>(currentIndex())].settle.abort_on_timeout;
    if (stop) return finish(t_s, true);
  }
  // Every step that ends as it starts is done here, so a chain of them (controller, move
  // with a plain step, push, mark) takes one loop step, as a person would expect.
  while (next_ < plan_.steps.size()) {
    const std::size_t i = next_++;
    if (begin(i, t_s, target)) return;  // it runs on
    publish(static_cast<int>(i), ExperimentEvent::Phase::kEnd, ExperimentEvent::Outcome::kDone,
            t_s);
  }
  finish(t_s, false);
}

bool ExperimentSequencer::begin(std::size_t i, double t_s, ExperimentTarget& target) {
  const ExperimentStep& s = plan_.steps[i];
  current_.store(static_cast<int>(i), std::memory_order_release);
  last_started_.store(static_cast<int>(i), std::memory_order_release);
  publish(static_cast<int>(i), ExperimentEvent::Phase::kStart, ExperimentEvent::Outcome::kDone,
          t_s);
  step_started_t_s_ = t_s;
  settled_since_t_s_ = -1.0;
  switch (s.kind) {
    case StepKind::kController:
      target.selectController(s.controller, t_s);
      return false;
    case StepKind::kMove:
      target.selectController(s.controller, t_s);  // the same law, prepared for this target
      step_ends_t_s_ = target.planMove(s.target, s.trajectory, t_s);
      return step_ends_t_s_ > t_s;
    case StepKind::kWait:
      step_ends_t_s_ = t_s + s.duration_s;
      return s.duration_s > 0.0;
    case StepKind::kSettle:
      return true;
    case StepKind::kPush:
      target.pushPayload(s.axis, s.rate_rad_s);
      return false;
    case StepKind::kPayload:
      target.setPayloadMassScale(s.mass_scale);
      return false;
    case StepKind::kFriction:
      target.setFriction(s.friction);
      return false;
    case StepKind::kMark:
      return false;
  }
  return false;
}

bool ExperimentSequencer::ended(double t_s, const CraneState& x, const ExperimentTarget& target,
                                ExperimentEvent::Outcome* outcome) {
  const ExperimentStep& s = plan_.steps[static_cast<std::size_t>(currentIndex())];
  // The loop's clock is a multiple of its period, the end a sum of durations: a microsecond
  // of slack keeps an end due at exactly t from slipping to the next step by rounding.
  constexpr double kSlack_s = 1e-6;
  if (s.kind == StepKind::kMove || s.kind == StepKind::kWait)
    return t_s + kSlack_s >= step_ends_t_s_;
  if (s.kind != StepKind::kSettle) return true;
  const Vec2 goal = target.moveTarget();
  const SettleCriteria& c = s.settle;
  const bool within = std::abs(x.q[kX] - goal[0]) <= c.x_m &&
                      std::abs(x.q[kTheta] - goal[1]) <= c.theta_rad &&
                      std::abs(x.q[kAlpha]) <= c.swing_rad && std::abs(x.q[kBeta]) <= c.swing_rad;
  if (!within) {
    settled_since_t_s_ = -1.0;
  } else if (settled_since_t_s_ < 0.0) {
    settled_since_t_s_ = t_s;
  }
  if (settled_since_t_s_ >= 0.0 && t_s - settled_since_t_s_ + kSlack_s >= c.hold_s) return true;
  if (t_s - step_started_t_s_ + kSlack_s >= c.timeout_s) {
    *outcome = ExperimentEvent::Outcome::kTimeout;
    return true;
  }
  return false;
}

void ExperimentSequencer::abort(double t_s) {
  if (!started() || finished()) return;
  if (currentIndex() >= 0)
    publish(currentIndex(), ExperimentEvent::Phase::kEnd, ExperimentEvent::Outcome::kAborted, t_s);
  finish(t_s, true);
}

void ExperimentSequencer::finish(double t_s, bool failed) {
  failed_.store(failed, std::memory_order_release);
  current_.store(-1, std::memory_order_release);
  publish(-1, ExperimentEvent::Phase::kEnd,
          failed ? ExperimentEvent::Outcome::kAborted : ExperimentEvent::Outcome::kDone, t_s);
  finished_.store(true, std::memory_order_release);
}

void ExperimentSequencer::publish(int index, ExperimentEvent::Phase phase,
                                  ExperimentEvent::Outcome outcome, double t_s) {
  ExperimentEvent e;
  e.t_s = t_s;
  e.index = index;
  e.phase = phase;
  e.outcome = outcome;
  if (index >= 0) {
    const ExperimentStep& s = plan_.steps[static_cast<std::size_t>(index)];
    e.file_step = s.file_step;
    e.repetition = s.repetition;
    e.kind = s.kind;
    e.label = s.label;
  }
  events_.push(e);
}

}  // namespace cranelab

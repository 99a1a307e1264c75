// The experiment sequencer (core/experiment/): which steps start and end when, what they
// do to the loop, and the events they leave, against a recording fake of the loop.
#include "experiment/experiment_sequencer.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "control/controller_registry.h"
#include "dynamics/plant_model.h"

namespace cranelab {
namespace {

/// The loop as the steps see it: records every call; a move lasts `move_s`.
struct FakeLoop final : ExperimentTarget {
  std::vector<std::string> calls;
  double move_s = 0.0;
  Vec2 target = Vec2::Zero();
  void selectController(const ControllerSettings& s, double) override {
    calls.push_back(std::string("controller ") + controllerInfo(s.controller).name);
  }
  double planMove(const Vec2& to, const TrajectoryConfig&, double t_s) override {
    target = to;
    calls.push_back("move");
    return t_s + move_s;
  }
  Vec2 moveTarget() const override { return target; }
  void pushPayload(Coord axis, double rate) override {
    calls.push_back(std::string("push ") + (axis == kAlpha ? "alpha " : "beta ") +
                    std::to_string(rate));
  }
  void setPayloadMassScale(double scale) override {
    calls.push_back("payload " + std::to_string(scale));
  }
  void setFriction(bool on) override { calls.push_back(on ? "friction on" : "friction off"); }
};

ExperimentStep step(StepKind kind, int file_step) {
  ExperimentStep s;
  s.kind = kind;
  s.file_step = file_step;
  return s;
}

ExperimentStep moveTo(double x, double theta, int file_step) {
  ExperimentStep s = step(StepKind::kMove, file_step);
  s.target = Vec2(x, theta);
  s.controller = defaultControllerSettings(findController("smc"));
  return s;
}

std::vector<ExperimentEvent> drain(ExperimentSequencer& q) {
  std::vector<ExperimentEvent> events;
  ExperimentEvent e;
  while (q.popEvent(&e)) events.push_back(e);
  return events;
}

/// "start move 1 @0.000" ... for comparing sequences at a glance.
std::string describe(const ExperimentEvent& e) {
  char text[96];
  std::snprintf(text, sizeof text, "%s %s %d %s @%.3f",
                e.phase == ExperimentEvent::Phase::kStart ? "start" : "end",
                e.wholeExperiment() ? "experiment" : stepKindName(e.kind), e.file_step,
                e.phase == ExperimentEvent::Phase::kEnd ? eventOutcomeName(e.outcome) : "-", e.t_s);
  return text;
}

std::vector<std::string> describeAll(const std::vector<ExperimentEvent>& events) {
  std::vector<std::string> out;
  for (const ExperimentEvent& e : events) out.push_back(describe(e));
  return out;
}

/// Steps the sequencer at 1 ms from t0 until it finishes or t_end; the state from `at(t)`.
template <typename State>
double runUntilFinished(ExperimentSequencer& q, FakeLoop& loop, double t0, double t_end, State at) {
  for (long k = 0;; ++k) {
    const double t = t0 + 0.001 * static_cast<double>(k);
    q.step(t, at(t), loop);
    if (q.finished() || t >= t_end) return t;
  }
}

CraneState atTarget(const Vec2& target) {
  CraneState x;
  x.q[kX] = target[0];
  x.q[kTheta] = target[1];
  return x;
}

TEST(ExperimentSequencer, StepsThatActAtOnceAllRunInOneLoopStepInFileOrder) {
  Experiment plan;
  ExperimentStep controller = step(StepKind::kController, 0);
  controller.controller = defaultControllerSettings(findController("ismc"));
  ExperimentStep push = step(StepKind::kPush, 2);
  push.axis = kBeta;
  push.rate_rad_s = 0.25;
  ExperimentStep payload = step(StepKind::kPayload, 3);
  payload.mass_scale = 1.5;
  ExperimentStep friction = step(StepKind::kFriction, 4);
  friction.friction = false;
  plan.steps = {controller, moveTo(0.3, 1.0, 1), push, payload, friction, step(StepKind::kMark, 5)};
  ExperimentSequencer q(plan);
  FakeLoop loop;
  q.step(2.0, CraneState{}, loop);
  EXPECT_TRUE(q.finished());
  EXPECT_TRUE(q.succeeded());
  EXPECT_EQ(loop.calls,
            (std::vector<std::string>{"controller ismc", "controller smc", "move",
                                      "push beta 0.250000", "payload 1.500000", "friction off"}));
  const std::vector<std::string> expected = {
      "start experiment -1 - @2.000", "start controller 0 - @2.000",
      "end controller 0 done @2.000", "start move 1 - @2.000",
      "end move 1 done @2.000",       "start push 2 - @2.000",
      "end push 2 done @2.000",       "start payload 3 - @2.000",
      "end payload 3 done @2.000",    "start friction 4 - @2.000",
      "end friction 4 done @2.000",   "start mark 5 - @2.000",
      "end mark 5 done @2.000",       "end experiment -1 done @2.000"};
  EXPECT_EQ(describeAll(drain(q)), expected);
}

TEST(ExperimentSequencer, AWaitEndsAtItsDurationOnTheLoopsClock) {
  Experiment plan;
  ExperimentStep wait = step(StepKind::kWait, 0);
  wait.duration_s = 1.5;
  plan.steps = {wait, step(StepKind::kMark, 1)};
  ExperimentSequencer q(plan);
  FakeLoop loop;
  const double end = runUntilFinished(q, loop, 0.0, 10.0, [](double) { return CraneState{}; });
  EXPECT_NEAR(end, 1.5, 1e-9);
  const std::vector<ExperimentEvent> events = drain(q);
  ASSERT_EQ(events.size(), 6u);
  EXPECT_EQ(describe(events[2]), "end wait 0 done @1.500");
}

TEST(ExperimentSequencer, AMoveEndsWhenItsReferenceReachesTheTarget) {
  Experiment plan;
  plan.steps = {moveTo(0.3, 1.0, 0), step(StepKind::kMark, 1)};
  ExperimentSequencer q(plan);
  FakeLoop loop;
  loop.move_s = 2.25;  // an S-curve's duration
  const double end = runUntilFinished(q, loop, 0.5, 10.0, [](double) { return CraneState{}; });
  EXPECT_NEAR(end, 2.75, 1e-9);
}

TEST(ExperimentSequencer, ASettleStepNeedsEveryToleranceForTheWholeHold) {
  Experiment plan;
  ExperimentStep settle = step(StepKind::kSettle, 1);
  settle.settle.hold_s = 0.5;
  plan.steps = {moveTo(0.3, 1.0, 0), settle};
  ExperimentSequencer q(plan);
  FakeLoop loop;
  // At the target from t = 1 s, but the payload swings 1 deg at t = 1.2 s: the hold
  // restarts there and ends 0.5 s after the swing is gone (t = 1.201 s).
  const double end = runUntilFinished(q, loop, 0.0, 10.0, [](double t) {
    CraneState x = atTarget(t >= 1.0 ? Vec2(0.3, 1.0) : Vec2(0.0, 0.0));
    if (std::abs(t - 1.2) < 1e-9) x.q[kAlpha] = 0.0175;
    return x;
  });
  EXPECT_NEAR(end, 1.701, 1e-9);
  EXPECT_TRUE(q.succeeded());
}

TEST(ExperimentSequencer, ASettleTimeoutEndsTheExperimentUnlessToldToGoOn) {
  for (const bool abort : {true, false}) {
    Experiment plan;
    ExperimentStep settle = step(StepKind::kSettle, 1);
    settle.settle.timeout_s = 2.0;
    settle.settle.abort_on_timeout = abort;
    plan.steps = {moveTo(0.3, 1.0, 0), settle, step(StepKind::kMark, 2)};
    ExperimentSequencer q(plan);
    FakeLoop loop;
    // 1 cm short of the target for ever (friction holds the trolley).
    runUntilFinished(q, loop, 0.0, 10.0, [](double) { return atTarget(Vec2(0.29, 1.0)); });
    ASSERT_TRUE(q.finished());
    EXPECT_EQ(q.succeeded(), !abort);
    const std::vector<std::string> events = describeAll(drain(q));
    EXPECT_EQ(events[4], "end settle 1 timeout @2.000");
    EXPECT_EQ(events.back(),
              abort ? "end experiment -1 aborted @2.000" : "end experiment -1 done @2.000");
    EXPECT_EQ(events.size(), abort ? 6u : 8u);  // going on: the mark ran too
  }
}

TEST(ExperimentSequencer, AStopDuringAStepAbortsItAndTheExperiment) {
  Experiment plan;
  ExperimentStep wait = step(StepKind::kWait, 0);
  wait.duration_s = 5.0;
  plan.steps = {wait, step(StepKind::kMark, 1)};
  ExperimentSequencer q(plan);
  FakeLoop loop;
  q.step(0.0, CraneState{}, loop);
  q.step(0.001, CraneState{}, loop);
  EXPECT_EQ(q.currentIndex(), 0);
  q.abort(0.002);
  q.abort(0.003);                     // once only
  q.step(0.004, CraneState{}, loop);  // and nothing after
  EXPECT_TRUE(q.finished());
  EXPECT_FALSE(q.succeeded());
  EXPECT_EQ(q.currentIndex(), -1);
  EXPECT_EQ(
      describeAll(drain(q)),
      (std::vector<std::string>{"start experiment -1 - @0.000", "start wait 0 - @0.000",
                                "end wait 0 aborted @0.002", "end experiment -1 aborted @0.002"}));
}

TEST(ExperimentSequencer, AnAbortBeforeTheStartLeavesNoEvent) {
  Experiment plan;
  plan.steps = {step(StepKind::kMark, 0)};
  ExperimentSequencer q(plan);
  q.abort(1.0);
  EXPECT_FALSE(q.started());
  EXPECT_FALSE(q.finished());
  EXPECT_TRUE(drain(q).empty());
}

TEST(ExperimentSequencer, EventsKeepTheStepsFileIndexRepetitionAndMarkLabel) {
  Experiment plan;
  for (int pass = 0; pass < 3; ++pass) {
    ExperimentStep mark = step(StepKind::kMark, 4);
    mark.repetition = pass;
    std::snprintf(mark.label.data(), mark.label.size(), "pass %d", pass);
    plan.steps.push_back(mark);
  }
  ExperimentSequencer q(plan);
  FakeLoop loop;
  q.step(0.0, CraneState{}, loop);
  const std::vector<ExperimentEvent> events = drain(q);
  ASSERT_EQ(events.size(), 8u);
  for (int pass = 0; pass < 3; ++pass) {
    const ExperimentEvent& end = events[static_cast<std::size_t>(2 + 2 * pass)];
    EXPECT_EQ(end.file_step, 4);
    EXPECT_EQ(end.repetition, pass);
    EXPECT_EQ(std::string(end.label.data()), "pass " + std::to_string(pass));
  }
}

TEST(ExperimentSequencer, AFullEventRingDropsAndCountsInsteadOfBlocking) {
  Experiment plan;
  for (int i = 0; i < 10; ++i) plan.steps.push_back(step(StepKind::kMark, i));
  ExperimentSequencer q(plan, 4);
  FakeLoop loop;
  q.step(0.0, CraneState{}, loop);
  EXPECT_TRUE(q.finished());
  EXPECT_EQ(drain(q).size(), 4u);
  EXPECT_EQ(q.eventsDropped(), 22u - 4u);
}

TEST(PrepareExperiment, MovesCarryTheControllerInCommandPreparedForTheirTarget) {
  const auto nominal = makePlantModel(ModelKind::kPaper, CraneParameters{});
  Experiment plan;
  ExperimentStep lqr = step(StepKind::kController, 1);
  lqr.controller = defaultControllerSettings(findController("lqr"));
  plan.steps = {moveTo(0.2, 0.5, 0), lqr, moveTo(0.4, 2.0, 2)};
  const ControllerSettings initial = defaultControllerSettings(findController("ismc"));
  ASSERT_EQ(prepareExperiment(&plan, *nominal, initial, Vec2(0.1, 0.0)), "");
  EXPECT_EQ(plan.steps[0].controller.controller, findController("ismc"));
  EXPECT_EQ(plan.steps[2].controller.controller, findController("lqr"));
  // The LQR's gain is computed about each target: the same settings prepared for another
  // target are what the loop would otherwise be handed.
  ControllerSettings elsewhere = lqr.controller;
  ASSERT_EQ(prepareController(*nominal, &elsewhere, Vec2(0.4, 2.0)), "");
  EXPECT_EQ(plan.steps[2].controller, elsewhere);
}

TEST(PrepareExperiment, AnUnusableControllerNamesItsStep) {
  const auto nominal = makePlantModel(ModelKind::kPaper, CraneParameters{});
  Experiment plan;
  ExperimentStep smc = step(StepKind::kController, 3);
  smc.controller = defaultControllerSettings(findController("smc"));
  smc.controller.values.fill(-1.0);
  plan.steps = {smc};
  const std::string problem = prepareExperiment(
      &plan, *nominal, defaultControllerSettings(findController("ismc")), Vec2(0.3, 2.0));
  EXPECT_EQ(problem.rfind("step 3 (controller): smc: ", 0), 0u) << problem;
}

}  // namespace
}  // namespace cranelab

// An experiment inside the control loop (core/runtime/loop_core.cpp, docs/experiments.md),
// free-running on the simulated crane: its steps reach the crane (a push, a payload
// change), the payload and friction come back at its end however it ends, its first step
// starts the control afresh whatever controller the loop held, a fault aborts it, and a
// batch run (start_at_launch) does not start again after its end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "recorder.h"
#include "runtime/control_loop.h"
#include "sim/simulator_backend.h"

namespace cranelab {
namespace {

ExperimentStep step(StepKind kind) {
  ExperimentStep s;
  s.kind = kind;
  return s;
}

ExperimentStep waitFor(double seconds) {
  ExperimentStep s = step(StepKind::kWait);
  s.duration_s = seconds;
  return s;
}

ExperimentStep moveTo(double x, double theta_rad) {
  ExperimentStep s = step(StepKind::kMove);
  s.target = Vec2(x, theta_rad);
  return s;
}

/// The plan prepared for the loop's default controller and set-point (as the runners do).
Experiment prepared(std::vector<ExperimentStep> steps,
                    const RuntimeParameters& params = RuntimeParameters{}) {
  Experiment plan;
  for (std::size_t i = 0; i < steps.size(); ++i) steps[i].file_step = static_cast<int>(i);
  plan.steps = std::move(steps);
  const auto nominal = makePlantModel(ModelKind::kPaper, CraneParameters{});
  EXPECT_EQ(prepareExperiment(&plan, *nominal, params.controller, params.setpoint), "");
  return plan;
}

/// Runs the loop free on `sim` for `steps` steps with the experiment; the samples.
std::vector<TelemetrySample> run(SimulatorBackend& sim, ExperimentSequencer& experiment,
                                 std::uint64_t steps,
                                 const RuntimeParameters& params = RuntimeParameters{},
                                 bool post_start_later = false) {
  test::Recorder recorder(steps);
  LoopConfig config;
  config.timing = LoopTiming::kFreeRun;
  config.max_steps = steps;
  config.observer = &recorder;
  config.experiment = &experiment;
  config.start_at_launch = true;
  ControlLoop loop(sim, config, params);
  if (post_start_later)
    recorder.on_step = [&](const TelemetrySample& s, const RuntimeParameters&) {
      if (experiment.finished() && s.state == LoopState::kIdle) loop.start();
    };
  EXPECT_TRUE(loop.launch().ok());
  loop.waitUntilFinished();
  return recorder.samples;
}

TEST(LoopExperiment, APushReachesTheSimulatedPayloadAtItsStep) {
  SimulatorBackend sim(SimulatorConfig{});
  ExperimentStep push = step(StepKind::kPush);
  push.axis = kBeta;
  push.rate_rad_s = 0.3;
  RuntimeParameters at_rest;  // holding the crane where it starts: nothing swings by itself
  at_rest.setpoint = Vec2::Zero();
  ExperimentSequencer e(prepared({waitFor(0.5), push, waitFor(0.5)}, at_rest));
  const auto samples = run(sim, e, 1200, at_rest);
  ASSERT_TRUE(e.succeeded());
  // Estimated beta' (quantised encoders): still before the push at 0.5 s, swinging after.
  double before = 0, after = 0;
  for (const TelemetrySample& s : samples) {
    double& peak = s.t_s < 0.5 ? before : after;
    peak = std::max(peak, std::abs(s.qd[kBeta]));
  }
  EXPECT_LT(before, 0.02);
  EXPECT_GT(after, 0.2);
}

TEST(LoopExperiment, PayloadAndFrictionComeBackAtTheEndHoweverItEnds) {
  for (const bool abort : {false, true}) {
    SimulatorBackend sim(SimulatorConfig{});
    ExperimentStep heavy = step(StepKind::kPayload);
    heavy.mass_scale = 2.0;
    ExperimentStep no_friction = step(StepKind::kFriction);
    no_friction.friction = false;
    // Aborted: the loop ends (max_steps) in the middle of the long wait.
    ExperimentSequencer e(prepared({heavy, no_friction, waitFor(abort ? 10.0 : 0.2)}));
    run(sim, e, 500);
    ASSERT_TRUE(e.finished());
    EXPECT_EQ(e.succeeded(), !abort);
    EXPECT_EQ(sim.crane().config().payload_mass_scale, 1.0) << (abort ? "aborted" : "done");
    EXPECT_EQ(sim.crane().config().friction, PlantConfig{}.friction);
  }
}

TEST(LoopExperiment, TheFirstStepStartsTheControlAfreshWhateverTheLoopHeld) {
  // The same file from two loops that held different controllers and set-points: the
  // experiment's own controller and move make the same run.
  const auto with = [](const char* held, Vec2 setpoint) {
    SimulatorBackend sim(SimulatorConfig{});
    RuntimeParameters params;
    params.controller = defaultControllerSettings(findController(held));
    params.setpoint = setpoint;
    ExperimentStep ismc = step(StepKind::kController);
    ismc.controller = defaultControllerSettings(findController("ismc"));
    ExperimentSequencer e(prepared({ismc, moveTo(0.2, 0.5), waitFor(2.0)}, params));
    const auto samples = run(sim, e, 2100, params);
    return samples.back().q;
  };
  const Vec4 a = with("smc", Vec2(0.3, 2.356)), b = with("pid", Vec2(0.1, -1.0));
  EXPECT_EQ(a, b) << "the end state after 2 s differs";
}

TEST(LoopExperiment, ABatchRunDoesNotStartAgainAfterItsEnd) {
  SimulatorBackend sim(SimulatorConfig{});
  ExperimentSequencer e(prepared({moveTo(0.1, 0.2), waitFor(0.3)}));
  const auto samples = run(sim, e, 3000, RuntimeParameters{}, /*post_start_later=*/true);
  ASSERT_TRUE(e.succeeded());
  const auto idle_at = std::find_if(samples.begin(), samples.end(), [&](const TelemetrySample& s) {
    return e.finished() && s.t_s > 0.3 && s.state == LoopState::kIdle;
  });
  ASSERT_NE(idle_at, samples.end()) << "the run ended with its stop ramp";
  EXPECT_TRUE(std::all_of(idle_at, samples.end(), [](const TelemetrySample& s) {
    return s.state == LoopState::kIdle;
  })) << "a start after the end drove the crane again";
}

}  // namespace
}  // namespace cranelab

// The ghost crane (core/runtime/ghost_run.h): a second simulated crane in the loop, run by
// a controller of its own on the main loop's reference, pushes and start/stop. On the
// ideal-sensing simulator (the loop computes what `cranelab simulate` computes, step for
// step) it must follow the main crane exactly when it runs the same controller, and be the
// offline simulation of its own controller when it runs another; it takes every push in the
// same step as the main crane; a diverging ghost stops alone; a real crane has none.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "fake_backend.h"
#include "recorder.h"
#include "runtime/control_loop.h"
#include "sim/closed_loop_simulation.h"
#include "sim/simulator_backend.h"

namespace cranelab {
namespace {

constexpr double kPush = 0.35;  // rad/s, the GUI's push

SimulatorConfig idealSimulator() {
  SimulatorConfig c;
  c.ideal_sensing = true;
  return c;
}

GhostSettings ghostRunning(const char* controller) {
  GhostSettings g;
  g.enabled = true;
  g.controller = defaultControllerSettings(findController(controller));
  return g;
}

/// The loop's parameters for `controller`, without the travel limits the offline runs lack
/// (x starts at 0, below the default x_min).
RuntimeParameters mainRunning(const char* controller) {
  RuntimeParameters p;
  p.controller = defaultControllerSettings(findController(controller));
  p.limits.x_min_m = -1.0;
  return p;
}

/// Free-runs `steps` steps on the ideal simulator with the ghost, driving from step 0; the
/// operator pushes alpha after the step `push_after` (in the loop thread, as any thread may).
std::vector<TelemetrySample> runWithGhost(const RuntimeParameters& params, const GhostSettings& g,
                                          std::uint64_t steps, std::uint64_t push_after,
                                          std::string* ghost_error = nullptr) {
  SimulatorBackend sim(idealSimulator());
  test::Recorder recorder(steps);
  LoopConfig config;
  config.timing = LoopTiming::kFreeRun;
  config.max_steps = steps;
  config.velocity_source = &sim;
  config.observer = &recorder;
  ControlLoop loop(sim, config, params);
  recorder.on_step = [&](const TelemetrySample& s, const RuntimeParameters&) {
    if (s.step == push_after) loop.pushPayload(kAlpha, kPush);
  };
  std::string error;
  EXPECT_TRUE(loop.setGhost(g, &error)) << error;
  if (ghost_error) *ghost_error = error;
  loop.start();
  EXPECT_TRUE(loop.launch().ok());
  loop.waitUntilFinished();
  return recorder.samples;
}

TEST(GhostRun, WithTheMainControllerAndGainsItFollowsTheMainCraneExactly) {
  const std::uint64_t steps = 10001;  // 10 s: the move to 0.3 m / 135 deg and a push at 5 s
  const auto samples = runWithGhost(mainRunning("ismc"), ghostRunning("ismc"), steps, 5000);
  ASSERT_EQ(samples.size(), steps);
  double worst_q = 0.0, worst_force = 0.0, peak_alpha = 0.0;
  for (const TelemetrySample& s : samples) {
    ASSERT_TRUE(s.ghost_on);
    ASSERT_FALSE(s.ghost_stopped);
    EXPECT_EQ(s.ghost_controller, findController("ismc"));
    worst_q = std::max(worst_q, (s.q - s.ghost_q).cwiseAbs().maxCoeff());
    worst_force = std::max(worst_force, (s.force - s.ghost_force).cwiseAbs().maxCoeff());
    if (s.t_s > 5.0) peak_alpha = std::max(peak_alpha, std::abs(s.ghost_q[kAlpha]));
  }
  EXPECT_EQ(worst_q, 0.0);
  EXPECT_EQ(worst_force, 0.0);
  EXPECT_NEAR(samples.back().q[kX], 0.3, 0.01);  // and it did move
  EXPECT_GT(peak_alpha, 0.02);                   // and the push did swing it (> 1.1 deg)
}

/// The offline ClosedLoopSimulation's step loop (closed_loop_simulation.cpp, run()), on the
/// simulation's own plant, controller and reference, with a push on alpha' applied before
/// the advance that starts at step `push_at_step` (what the simulator does with a pending
/// push). Without a push it is run() itself: the test checks that below.
std::vector<Sample> offlineWithPush(const SimulationConfig& config, long push_at_step) {
  const ClosedLoopSimulation sim(config);
  std::vector<Sample> out;
  const long n = std::lround(config.duration_s / config.dt_s);
  ClosedLoopState s{config.initial,
                    sim.controller().initialState(config.initial, sim.reference().at(0.0))};
  for (long k = 0; k <= n; ++k) {
    const double t = k * config.dt_s;
    const Reference r = sim.reference().at(t);
    const ControlOutput u = sim.controller().compute(s.x, r, s.z);
    const HeldInput in = sim.plant().holdDemand(u.force, s.x);
    out.push_back({t, s.x, u.force, in.duty, u.diagnostics, r});
    if (k == push_at_step) s.x.qd[kAlpha] += kPush;
    s = advanceClosedLoop(sim.plant(), sim.controller(), sim.reference(), s, t, in, config.dt_s);
  }
  return out;
}

TEST(GhostRun, AnotherControllerIsTheOfflineSimulationOfThatController) {
  // ISMC drives the main crane, SMC the ghost; the operator pushes after step 4000 (the push
  // acts over the advance from step 4000 to 4001).
  SimulationConfig offline;
  offline.plant.actuator = ActuatorMode::kPwm;  // as the simulator drives it
  offline.controller = defaultControllerSettings(findController("smc"));
  offline.duration_s = 10.0;
  std::vector<Sample> plain;
  ASSERT_TRUE(
      ClosedLoopSimulation(offline).run([&](const Sample& s) { plain.push_back(s); }).completed());
  const std::vector<Sample> unpushed = offlineWithPush(offline, -1);
  ASSERT_EQ(unpushed.size(), plain.size());
  for (std::size_t k = 0; k < plain.size(); ++k) ASSERT_EQ(unpushed[k].x.q, plain[k].x.q) << k;

  const std::vector<Sample> expected = offlineWithPush(offline, 4000);
  const auto samples = runWithGhost(mainRunning("ismc"), ghostRunning("smc"), 10001, 4000);
  ASSERT_EQ(samples.size(), expected.size());
  double worst_q = 0.0, worst_force = 0.0, main_vs_ghost = 0.0;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    worst_q = std::max(worst_q, (samples[k].ghost_q - expected[k].x.q).cwiseAbs().maxCoeff());
    worst_force =
        std::max(worst_force, (samples[k].ghost_force - expected[k].force).cwiseAbs().maxCoeff());
    main_vs_ghost =
        std::max(main_vs_ghost, std::abs(samples[k].ghost_q[kAlpha] - samples[k].q[kAlpha]));
  }
  // The same step function on the same numbers in the same order: equal to the bit, as the
  // main loop is to `cranelab simulate` (IdealSensing.ReproducesTheOfflineSimulation).
  EXPECT_EQ(worst_q, 0.0);
  EXPECT_EQ(worst_force, 0.0);
  EXPECT_GT(main_vs_ghost, 1e-3);  // and the two controllers did swing the payload differently
  EXPECT_EQ(samples.back().ghost_controller, findController("smc"));
}

/// The first step whose alpha (main) and ghost alpha differ from zero.
std::pair<std::size_t, std::size_t> firstSwing(const std::vector<TelemetrySample>& samples) {
  const auto swinging = [](double a) { return a != 0.0; };
  std::size_t main = samples.size(), ghost = samples.size();
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (main == samples.size() && swinging(samples[k].q[kAlpha])) main = k;
    if (ghost == samples.size() && swinging(samples[k].ghost_q[kAlpha])) ghost = k;
  }
  return {main, ghost};
}

TEST(GhostRun, AnOperatorPushReachesBothCranesInTheSameStep) {
  RuntimeParameters at_rest = mainRunning("ismc");
  at_rest.setpoint = Vec2::Zero();  // both hold the crane where it starts
  const auto samples = runWithGhost(at_rest, ghostRunning("smc"), 400, 200);
  const auto [main, ghost] = firstSwing(samples);
  EXPECT_EQ(main, 201u);
  EXPECT_EQ(ghost, 201u);
  EXPECT_EQ(samples[201].q[kAlpha], samples[201].ghost_q[kAlpha]);  // the same kick, alike
}

TEST(GhostRun, AnExperimentsPushReachesBothCranesInTheSameStep) {
  SimulatorBackend sim(idealSimulator());
  RuntimeParameters at_rest = mainRunning("ismc");
  at_rest.setpoint = Vec2::Zero();
  Experiment plan;
  ExperimentStep wait, push, rest;
  wait.kind = rest.kind = StepKind::kWait;
  wait.duration_s = rest.duration_s = 0.2;
  push.kind = StepKind::kPush;
  push.axis = kAlpha;
  push.rate_rad_s = kPush;
  plan.steps = {wait, push, rest};
  for (std::size_t i = 0; i < plan.steps.size(); ++i) plan.steps[i].file_step = static_cast<int>(i);
  const auto nominal = makePlantModel(ModelKind::kPaper, CraneParameters{});
  ASSERT_EQ(prepareExperiment(&plan, *nominal, at_rest.controller, at_rest.setpoint), "");
  ExperimentSequencer experiment(plan);
  test::Recorder recorder(600);
  LoopConfig config;
  config.timing = LoopTiming::kFreeRun;
  config.max_steps = 600;
  config.velocity_source = &sim;
  config.observer = &recorder;
  config.experiment = &experiment;
  config.start_at_launch = true;
  ControlLoop loop(sim, config, at_rest);
  ASSERT_TRUE(loop.setGhost(ghostRunning("smc"), nullptr));
  ASSERT_TRUE(loop.launch().ok());
  loop.waitUntilFinished();
  const auto [main, ghost] = firstSwing(recorder.samples);
  ASSERT_LT(main, recorder.samples.size());
  EXPECT_NEAR(recorder.samples[main].t_s, 0.2, 0.0015);  // the push step at 0.2 s
  EXPECT_EQ(ghost, main);
}

TEST(GhostRun, ADivergingGhostIsStoppedAndFlaggedWhileTheMainLoopRunsOn) {
  // A ghost without control (`none`: zero force, the trolley coasts) keeps its swing; the
  // main ISMC damps it from the start. The push (0.35 rad/s) swings the ghost to 5.05 deg and
  // the main crane to 4.12 deg: a 4.6 deg swing limit trips the ghost only.
  RuntimeParameters params = mainRunning("ismc");
  params.setpoint = Vec2::Zero();
  params.limits.swing_limit_rad = 4.6 * M_PI / 180.0;
  const auto samples = runWithGhost(params, ghostRunning("none"), 3000, 100);
  ASSERT_EQ(samples.size(), 3000u);
  const auto stopped = std::find_if(samples.begin(), samples.end(),
                                    [](const TelemetrySample& s) { return s.ghost_stopped; });
  double main_peak = 0.0, ghost_peak = 0.0;
  for (const TelemetrySample& s : samples) {
    main_peak = std::max(main_peak, std::abs(s.q[kAlpha]));
    ghost_peak = std::max(ghost_peak, std::abs(s.ghost_q[kAlpha]));
  }
  ASSERT_NE(stopped, samples.end())
      << "the ghost never reached its swing limit: main " << main_peak * 180 / M_PI << " ghost "
      << ghost_peak * 180 / M_PI;
  EXPECT_EQ(samples.back().state, LoopState::kRunning) << faultMessage(samples.back().fault);
  EXPECT_EQ(samples.back().fault, FaultCode::kNone);
  EXPECT_TRUE(samples.back().ghost_on);
  EXPECT_TRUE(samples.back().ghost_stopped);
  EXPECT_EQ(samples.back().ghost_q, stopped->ghost_q);  // its pose is held from then on
}

TEST(GhostRun, IsRefusedOnARealCrane) {
  test::FakeBackend serial;
  LoopConfig config;
  config.timing = LoopTiming::kFreeRun;
  config.max_steps = 10;
  ControlLoop loop(serial, config);
  std::string error;
  EXPECT_FALSE(loop.setGhost(ghostRunning("smc"), &error));
  EXPECT_NE(error.find("simulator only"), std::string::npos) << error;
  EXPECT_TRUE(loop.setGhost(GhostSettings{}, &error)) << "switching it off is always fine";
  EXPECT_FALSE(loop.ghost().enabled);
}

TEST(GhostRun, SettingsItsControllerRefusesAreRefused) {
  SimulatorBackend sim(idealSimulator());
  ControlLoop loop(sim, LoopConfig{});
  GhostSettings g = ghostRunning("smc");
  g.controller.values[0] = -1.0;  // a gain below its schema's minimum
  std::string error;
  EXPECT_FALSE(loop.setGhost(g, &error));
  EXPECT_EQ(error.rfind("ghost smc", 0), 0u) << error;
  EXPECT_FALSE(loop.ghost().enabled);
}

TEST(GhostRun, WhenOffTheSamplesSayNothingOfIt) {
  const auto samples = runWithGhost(mainRunning("ismc"), GhostSettings{}, 50, 1000);
  for (const TelemetrySample& s : samples) {
    EXPECT_FALSE(s.ghost_on);
    EXPECT_EQ(s.ghost_q, Vec4::Zero());
  }
}

}  // namespace
}  // namespace cranelab

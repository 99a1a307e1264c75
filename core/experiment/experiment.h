#pragma once
// An experiment: a protocol of steps the loop runs by itself, the same in `cranelab
// simulate --experiment`, `cranelab run --experiment` and the GUI (docs/experiments.md).
// This is the file's content after loading (app/config/experiment_json.h): units SI and
// radians, controllers prepared, repeat blocks unrolled. Every step keeps the index of
// its object in the file, so events name the step a person wrote.
//
// Steps that act at once (controller, push, payload, friction, mark) start and end in the
// same loop step; a move ends when its reference reaches the target (at once for a plain
// step); wait and settle take time.
#include <array>
#include <string>
#include <vector>

#include "control/controller.h"
#include "dynamics/plant_model.h"
#include "trajectory/reference_generator.h"

namespace cranelab {

enum class StepKind { kController, kMove, kWait, kSettle, kPush, kPayload, kFriction, kMark };

/// "controller", "move", "wait", "settle", "push", "payload", "friction", "mark": the
/// file's key and the events' `kind`.
const char* stepKindName(StepKind kind);
/// Steps that change the simulated crane itself: refused on a real crane before the run.
bool simulatorOnly(StepKind kind);

/// When a settle step is done: every tolerance met without a break for hold_s.
struct SettleCriteria {
  double x_m = 0.005;          ///< |x - x_d|
  double theta_rad = 0.00873;  ///< |theta - theta_d| (0.5 deg)
  double swing_rad = 0.00873;  ///< |alpha| and |beta| (0.5 deg)
  double hold_s = 0.5;
  double timeout_s = 30.0;       ///< not settled by then: the step ends "timeout"
  bool abort_on_timeout = true;  ///< ... and the experiment with it (else it goes on)
};

struct ExperimentStep {
  StepKind kind = StepKind::kMark;
  int file_step = 0;   ///< index of the step's object in the file (depth first, from 0)
  int repetition = 0;  ///< which pass of its innermost repeat block (0 outside one)
  /// kController: the settings, prepared for the target in effect. kMove: the controller
  /// in command, prepared again for the move's target (an LQR linearises about it).
  ControllerSettings controller;
  Vec2 target = Vec2::Zero();    ///< kMove: [x_d m, theta_d rad]
  TrajectoryConfig trajectory;   ///< kMove
  double duration_s = 0.0;       ///< kWait
  SettleCriteria settle;         ///< kSettle
  Coord axis = kAlpha;           ///< kPush: kAlpha or kBeta
  double rate_rad_s = 0.0;       ///< kPush: added to the swing rate
  double mass_scale = 1.0;       ///< kPayload: simulated payload / nominal payload
  bool friction = true;          ///< kFriction
  std::array<char, 48> label{};  ///< kMark: the mark's name (fixed size: events copy it)
};

struct Experiment {
  int version = 1;
  std::string name;
  std::string path;  ///< where it was loaded from (for side files), may be empty
  std::vector<ExperimentStep> steps;
  /// The first simulator-only step, or nullptr.
  const ExperimentStep* firstSimulatorOnlyStep() const;
};

/// Off the loop, before a run: prepares every controller step for the target in effect
/// there, and gives every move the controller in command prepared for the move's target.
/// `initial` is the controller the run starts with, `initial_target` its set-point.
/// Empty on success, else "step N (KIND): the controller's problem".
std::string prepareExperiment(Experiment* experiment, const PlantModel& nominal,
                              const ControllerSettings& initial, const Vec2& initial_target);

}  // namespace cranelab

#pragma once
// Headless closed-loop simulation of the paper's study: the controller is
// evaluated once per step from the state at the step's start and held
// (zero-order hold); the plant and the controller's integral of e_a are
// advanced together in one RK4 step, as a continuous integrator under ode4.
// The run stops cleanly, with a reason, on a non-finite state, a swing angle
// beyond the limit, or a control-law error.
#include <functional>
#include <memory>
#include <string>

#include "control/sliding_mode_controller.h"
#include "sim/plant.h"

namespace cranelab {

struct SimulationConfig {
  CraneParameters params;
  PlantConfig plant;
  ModelKind nominal_model = ModelKind::kPaper;
  ControllerConfig controller;
  CraneState initial;
  Vec2 setpoint{0.3, 2.356194490192345};  ///< [x_d m, theta_d rad] = [0.3 m, 135 deg]
  double duration_s = 30.0;
  double dt_s = 0.001;
  double swing_limit_rad = 1.3962634015954636;  ///< 80 deg
};

/// One row of the trajectory: the state at t_k and what is applied over [t_k, t_k+1).
struct Sample {
  double t = 0.0;
  CraneState x;
  Vec2 force = Vec2::Zero();  ///< [F_x N, F_theta N m]
  Vec2 duty = Vec2::Zero();   ///< [U_x, U_theta] in [-1, 1]
  Vec2 surface = Vec2::Zero();
};

enum class StopReason { kCompleted, kNonFiniteState, kSwingLimit, kControlError };

struct SimulationOutcome {
  StopReason reason = StopReason::kCompleted;
  std::string message;  ///< human-readable reason; empty when completed
  double t_end_s = 0.0;
  long steps = 0;
  bool completed() const { return reason == StopReason::kCompleted; }
};

class ClosedLoopSimulation {
 public:
  explicit ClosedLoopSimulation(const SimulationConfig& config);

  /// Runs to the end or to an early stop; calls on_sample for every step boundary
  /// t_0 .. t_N (the last row holds the final state and the control it would get).
  SimulationOutcome run(const std::function<void(const Sample&)>& on_sample);

  const Plant& plant() const { return plant_; }
  const SlidingModeController& controller() const { return controller_; }

 private:
  /// Checks the state at a step boundary; empty string when it may go on.
  std::string stateProblem(const CraneState& x) const;
  CraneState advance(const CraneState& x, ControllerState* z, const HeldInput& in) const;

  SimulationConfig config_;
  Plant plant_;
  std::unique_ptr<PlantModel> nominal_;
  SlidingModeController controller_;
};

}  // namespace cranelab

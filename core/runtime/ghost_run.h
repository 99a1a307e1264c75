#pragma once
// The ghost crane (docs/runtime.md 3.10): a second simulated crane beside the loop's
// simulator, with the same plant (parameters, friction, payload), run by a second
// controller of the operator's choice with its own settings, so that two controllers can
// be compared live on the same moves and pushes.
//
// LoopCore drives it in its own thread, in lock-step with the main crane:
//   advance(), right after the main read: the ghost crane to the step's time under its
//     previous duty, its controller state z integrated with its plant in the same RK4
//     step (closed_loop_step.h), as an ideal-sensing simulator does for the main loop;
//   control(), after the main write: its law on its true state (ideal sensing: no
//     estimator, no encoders), for the main loop's reference q_d(t), its drives on while
//     the main drives are on and its duty ramped down with the main stop ramp.
// Pushes and payload/friction changes reach both cranes before the same advance. The
// ghost has no safety supervisor (no travel limits, no limit switches); a non-finite
// state, a swing beyond the loop's swing limit or a failing control law stops it (drives
// off, pose held) and flags it, without touching the main loop.
//
// Every registered controller has an instance here, made at construction (which
// allocates, off the loop): switching the ghost on or changing its settings configure()s
// one in the loop thread, as LoopCore::switchController does, and allocates nothing. Only
// a payload or friction change rebuilds its plant (an experiment's liberty, as for the
// main simulator).
#include <cstdint>
#include <memory>
#include <vector>

#include "control/controller_registry.h"
#include "dynamics/actuator.h"
#include "sim/simulated_crane.h"
#include "trajectory/reference_generator.h"

namespace cranelab {

/// What the operator asks of the ghost: on or off, and the controller it runs.
struct GhostSettings {
  bool enabled = false;
  /// Prepared by ControlLoop::setGhost() (off the loop), as RuntimeParameters::controller.
  ControllerSettings controller = defaultControllerSettings(findController("smc"));
  bool operator==(const GhostSettings&) const = default;
};

struct TelemetrySample;

class GhostRun {
 public:
  /// `plant`: the main simulator's crane configuration; controllers on `nominal` (which
  /// must outlive this), duties through the drive model of `nominal_params`.
  GhostRun(const SimulatedCraneConfig& plant, const PlantModel& nominal,
           const CraneParameters& nominal_params);
  GhostRun(const GhostRun&) = delete;
  GhostRun& operator=(const GhostRun&) = delete;

  // Loop thread only, from here on.
  /// New settings: off, or on with its controller, restarted at `from` (the main crane's
  /// true state now); a change of the prepared part only (an LQR gain re-prepared for a new
  /// set-point) keeps the run going.
  void apply(const GhostSettings& settings, const CraneState& from);
  /// The main drives come on: the ghost starts again from the main crane's true state, so
  /// both start each run alike (and a stopped ghost runs again).
  void restart(const CraneState& from);
  void push(Coord axis, double delta_rad_per_s);
  void advance(double dt_s, double swing_limit_rad);
  /// `duty_factor`: the main stop ramp's factor (1 while running).
  void control(double t_s, const ReferenceGenerator& reference, bool controlling,
               double duty_factor);
  /// The ghost fields of the step's telemetry sample.
  void fill(TelemetrySample* sample) const;
  /// The simulated plant, for an experiment's payload and friction steps.
  SimulatedCrane& crane() { return crane_; }

  bool on() const { return on_; }
  bool stopped() const { return stopped_; }

 private:
  void stop();

  SimulatedCrane crane_;
  Actuators actuators_;
  std::vector<std::unique_ptr<Controller>> controllers_;  ///< one per registry entry
  Controller* controller_ = nullptr;
  ControllerId id_ = 0;
  ParameterValues values_{};  ///< what controller_ runs with (the prepared part aside)
  ControllerStateVector z_ = ControllerStateVector::Zero();
  Vec4 shown_q_ = Vec4::Zero();  ///< the last finite pose (held once stopped)
  Vec2 force_ = Vec2::Zero();
  bool on_ = false;
  bool stopped_ = false;  ///< diverged or its law failed: drives off until restarted
  bool driving_ = false;  ///< its drives are on
};

}  // namespace cranelab

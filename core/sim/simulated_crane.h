#pragma once
// The one simulated crane behind every simulated backend: the simulator backend
// (hal/sim/simulator_backend.h) and cranelab-emulator's device (hal/emulator/
// emulated_device.h) both drive this class, so the two cannot drift apart. It holds the
// plant (sim/plant.h) with its PWM drives and friction, the limit switches, the encoders
// (sim/sensor_model.h: quantisation, noise, delay), the model mismatch of robustness
// studies (payload-mass scale, friction, noise: the simulated plant only, never the
// controller's nominal model) and pushes on the payload. No clock and no threads of its
// own: the owner says how far to advance.
//
// Drives off (setDrivesEnabled(false)): the motors are not driven, a U = 0, but the
// back-EMF term -b q' of eqs. (2)-(3) still acts, so the crane brakes to rest with the
// drives' ~16 ms time constant (plus friction) instead of rolling on. Why: b =
// eta Kg^2 km^2 / (R r^2) is purely electrical, the back-EMF driving a current through
// the armature resistance; it acts whenever the armature circuit is closed, and the
// amplifier at zero duty closes it (the bridge conducts, the drive is shorted). On this
// crane "drives off" is zero duty on an enabled amplifier: the serial protocol has no
// amplifier-disable command, the host sends zero duties while its drives are off, and the
// device's watchdog zeroes the duty (docs/serial-protocol.md 6-7). The only case with an
// open armature (no -b q', true coasting) is an amplifier fault, which is not simulated.
// So a simulated crane with its drives off behaves the same whether the loop drives it
// directly (simulator backend, deactivated) or over the serial link (emulator with its
// watchdog tripped, or idle zero commands).
//
// Limit switches close at the configured positions, judged on the true (not the
// quantised) state. They only report (limitSwitchFlags()); stopping the drive onto a
// closed switch is the safety supervisor's job (core/runtime/safety_supervisor.h), as on
// the real crane, where the switches go to the controller board.
//
// An advance longer than max_step_s is integrated in equal sub-steps no longer than that,
// with the duty held throughout, as the amplifier would hold it.
//
// Threads: everything from one thread (the loop's or the emulator's), except
// requestSwingImpulse(), which may come from any thread and is applied at the next
// advance().
#include <atomic>
#include <cstdint>
#include <string>

#include "control/controller.h"
#include "sim/plant.h"
#include "sim/sensor_model.h"
#include "sim/simulated_crane_defaults.h"
#include "trajectory/reference_generator.h"

namespace cranelab {

struct SimulatedCraneConfig {
  CraneParameters params;  ///< nominal parameters; the mismatch below is applied to them
  ModelKind model = ModelKind::kPaper;
  /// Friction in the simulated plant (PlantConfig's type and default).
  decltype(PlantConfig::friction) friction = PlantConfig{}.friction;
  double payload_mass_scale = 1.0;  ///< simulated payload mass and inertia = scale x nominal
  CraneState initial;
  SensorModelConfig sensors;  ///< quantisation (default: the protocol's counts), noise, delay
  double max_step_s = sim_defaults::kMaxStep_s;  ///< longest single RK4 step
  /// Positions at which the limit switches close [min, max]; +-inf for none.
  Vec2 x_limit_switch_m = sim_defaults::xLimitSwitches_m();
  Vec2 theta_limit_switch_rad = sim_defaults::thetaLimitSwitches_rad();
};

class SimulatedCrane {
 public:
  /// Allocates the plant and the encoders' delay line (call outside a real-time loop).
  /// Starts at config.initial with the drives off.
  explicit SimulatedCrane(const SimulatedCraneConfig& config);
  SimulatedCrane(const SimulatedCrane&) = delete;
  SimulatedCrane& operator=(const SimulatedCrane&) = delete;

  /// Empty if the configuration can be simulated, else what is wrong with it.
  static std::string configProblem(const SimulatedCraneConfig& config);

  /// Back to config.initial, at rest as configured, drives off, encoders refilled.
  void reset();
  /// The crane at state x from now on (the ghost crane starts where the loop's crane is),
  /// encoders refilled there; drives, duty and pending pushes as they are.
  void setState(const CraneState& x) {
    state_ = x;
    sensors_.reset(state_.q);
  }
  /// Drives on: the held duty acts. Off: the duty is zero and setDuty() is ignored; the
  /// back-EMF braking still acts (see above). Either way the held duty restarts at zero.
  void setDrivesEnabled(bool on);
  /// The duty held from now on, saturated to [-1, 1]; ignored while the drives are off.
  void setDuty(const Vec2& duty);
  /// Advances the crane by dt_s under the held duty, then samples the encoders. Applies
  /// pending pushes first. dt_s <= 0 (or NaN) does nothing.
  void advance(double dt_s);
  /// From now on advance() integrates a controller's state z with the plant, in the same
  /// RK4 steps (closed_loop_step.h: what the offline simulation does); t0_s is the loop
  /// time of the state now (for the reference). The controller and reference must outlive
  /// the integration; stopIntegratingControllerState() ends it.
  void integrateControllerState(const Controller& controller, const ReferenceGenerator& reference,
                                const ControllerStateVector& z, double t0_s);
  void stopIntegratingControllerState() { co_controller_ = nullptr; }
  /// z after the last advance(), when one is being integrated.
  bool integratedControllerState(ControllerStateVector* z) const;
  /// Any thread: adds delta (rad/s) to alpha' (axis kAlpha) or beta' (kBeta) at the next
  /// advance(), as if the payload were struck. Other axes are ignored.
  void requestSwingImpulse(Coord axis, double delta_rad_per_s);
  /// The model mismatch from now on (payload scale > 0; friction on = PlantConfig's
  /// default with its static hold, off = none), the state kept. Rebuilds the plant.
  void setPayloadMassScale(double scale);
  void setFriction(bool on);
  /// The payload scale and friction of the configuration the crane was made with.
  void restoreConfiguredPlant();

  const CraneState& state() const { return state_; }
  /// Whether the simulated state is still finite (false: the simulation diverged).
  bool finite() const { return state_.q.allFinite() && state_.qd.allFinite(); }
  /// The positions the encoders report (quantised, noisy, delayed as configured).
  const Vec4& measuredPositions() const { return sensors_.reported(); }
  /// SensorFlag limit-switch bits (core/runtime/hardware_interface.h) of the true state.
  std::uint32_t limitSwitchFlags() const;
  bool drivesEnabled() const { return drives_enabled_; }
  /// The duty acting now: zero while the drives are off.
  const Vec2& duty() const { return input_.duty; }
  const SimulatedCraneConfig& config() const { return config_; }

 private:
  static CraneParameters simulatedParameters(const SimulatedCraneConfig& config);
  void applyPendingImpulses();
  void rebuildPlant();

  SimulatedCraneConfig config_;
  const SimulatedCraneConfig configured_;  ///< as made: what restoreConfiguredPlant() returns to
  Plant plant_;                            ///< PWM drives: force = a U - b q'
  SensorModel sensors_;
  CraneState state_;
  HeldInput input_;
  bool drives_enabled_ = false;
  const Controller* co_controller_ = nullptr;  ///< whose z advance() integrates, or none
  const ReferenceGenerator* co_reference_ = nullptr;
  ControllerStateVector co_z_ = ControllerStateVector::Zero();
  double co_t_s_ = 0.0;  ///< loop time of state_ for the reference
  std::atomic<double> pending_alpha_rate_{0.0};
  std::atomic<double> pending_beta_rate_{0.0};
};

}  // namespace cranelab

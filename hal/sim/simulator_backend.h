#pragma once
// The simulated crane behind the hardware interface, on the loop's clock: each read(t)
// first advances the core's Plant (PWM drives, RK4) to loop time t under the duty of
// the last write(), then reports the encoders there, as a real crane that kept moving
// would. (Advancing in write() by the step that had just passed made a frame read
// after a 97 ms stall of the loop show the crane 96 ms in the past; the estimator then
// saw 1 ms of motion in 97 ms and the controller demanded 109 N.)
//
// Model mismatch for robustness studies: friction on/off and a payload-mass scale
// (mass and payload inertia scaled together) apply to the simulated plant only,
// never to the controller's nominal model. Sensing: quantisation, seeded Gaussian
// noise and a transport delay (sensor_model.h), or "ideal sensing" (exact positions
// now) with the true velocities offered as a VelocitySource, so that the loop can
// bypass its estimator (LoopConfig::velocity_source = &backend).
//
// An advance longer than max_step_s (a loop that overran and skipped periods) is
// integrated in equal sub-steps no longer than that, with the duty held throughout,
// as the amplifier would hold it; one RK4 step of tens of milliseconds would be
// unstable against the drives' ~16 ms back-EMF time constant.
//
// Deactivated drives coast: the amplifier is off, so no back-EMF braking either,
// only friction. Limit switches close at the configured positions (defaults outside
// the software travel limits). A swing impulse (a sudden change of alpha' or beta',
// as if the payload were struck) may be requested from any thread; it is applied at
// the next advance.
//
// Threads: every HardwareInterface call and trueState() from the loop's thread (or
// before launch / after shutdown); requestSwingImpulse() from any thread.
#include <atomic>
#include <limits>
#include <string>

#include "runtime/hardware_interface.h"
#include "runtime/velocity_source.h"
#include "sim/plant.h"
#include "sim/sensor_model.h"

namespace cranelab {

struct SimulatorConfig {
  CraneParameters params;
  ModelKind model = ModelKind::kPaper;
  bool friction = true;
  double payload_mass_scale = 1.0;  ///< simulated payload = scale x the nominal one
  CraneState initial;
  SensorModelConfig sensors;
  bool ideal_sensing = false;  ///< exact, undelayed positions; velocities() is the truth
  double max_step_s = 0.001;   ///< longest single RK4 step of the plant
  /// Positions at which the limit switches close [min, max]; +-inf for none.
  Vec2 x_limit_switch_m{-0.01, 0.60};
  Vec2 theta_limit_switch_rad{-std::numeric_limits<double>::infinity(),
                              std::numeric_limits<double>::infinity()};
};

class SimulatorBackend final : public HardwareInterface, public VelocitySource {
 public:
  explicit SimulatorBackend(const SimulatorConfig& config);

  HwResult configure() override;
  HwResult activate() override;
  HwResult deactivate() override;
  HwResult cleanup() override;
  HwResult read(double t, double dt, SensorFrame* out) override;
  HwResult write(double t, double dt, const ActuatorCommand& command) override;
  std::string name() const override { return "simulator"; }
  /// The simulated encoders' counts; zero with ideal sensing (exact positions).
  Vec4 encoderResolution() const override {
    return config_.ideal_sensing ? Vec4::Zero() : config_.sensors.resolution;
  }

  /// The true velocities of the simulated state (VelocitySource).
  Vec4 velocities() const override { return state_.qd; }
  /// Any thread: adds delta (rad/s) to alpha' (axis kAlpha) or beta' (kBeta) at the
  /// next advance. Other axes are ignored.
  void requestSwingImpulse(Coord axis, double delta_rad_per_s);
  /// The true simulated state (loop thread, or while the loop is not running).
  const CraneState& trueState() const { return state_; }

 private:
  static CraneParameters simulatedParameters(const SimulatorConfig& config);
  void applyPendingImpulses();
  /// Advances the crane to loop time t under the held duty (sub-steps of at most
  /// max_step_s) and samples the encoders. A t before the crane's own time means a new
  /// loop clock: the crane continues from where it is.
  void advanceTo(double t);
  std::uint32_t limitSwitchFlags() const;

  SimulatorConfig config_;
  Plant driven_;    ///< amplifier on: force = a U - b q'
  Plant coasting_;  ///< amplifier off: no drive force at all
  SensorModel sensors_;
  CraneState state_;
  bool active_ = false;
  double plant_t_ = 0.0;           ///< loop time the state is at
  Vec2 held_duty_ = Vec2::Zero();  ///< the last write's duty, held until the next
  std::uint32_t sequence_ = 0;
  std::atomic<double> pending_alpha_rate_{0.0};
  std::atomic<double> pending_beta_rate_{0.0};
};

}  // namespace cranelab

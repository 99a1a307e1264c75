#pragma once
// The simulated crane (core/sim/simulated_crane.h) behind the hardware interface, on the
// loop's clock: each read(t) first advances the crane to loop time t under the duty of
// the last write(), then reports the encoders there, as a real crane that kept moving
// would. A frame read after a stall of the loop therefore shows where the crane is now
// (docs/runtime.md, section 8.1, says what advancing in write() did instead).
//
// activate() switches the crane's drives on, deactivate() off; what the crane does with
// the drives off (back-EMF braking, no coasting) is decided and explained once, in
// simulated_crane.h, and the emulator behaves the same.
//
// Sensing: the crane's encoders (quantisation, noise, delay), or "ideal sensing" (exact
// positions now) with the true velocities offered as a VelocitySource, so that the loop
// can bypass its estimator (LoopConfig::velocity_source = &backend). With ideal sensing the
// backend also integrates the controller's state with the plant
// (ControllerStateIntegration), so the loop reproduces `cranelab simulate` step for step.
//
// Threads: every HardwareInterface call and trueState() from the loop's thread (or
// before launch / after shutdown); requestSwingImpulse() from any thread.
#include <string>

#include "runtime/controller_state_integration.h"
#include "runtime/hardware_interface.h"
#include "runtime/simulated_hardware.h"
#include "runtime/velocity_source.h"
#include "sim/simulated_crane.h"

namespace cranelab {

struct SimulatorConfig : SimulatedCraneConfig {
  bool ideal_sensing = false;  ///< exact, undelayed positions; velocities() is the truth
};

class SimulatorBackend final : public HardwareInterface,
                               public VelocitySource,
                               public SimulatedHardware,
                               public ControllerStateIntegration {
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
  Vec4 velocities() const override { return crane_.state().qd; }
  /// Any thread (SimulatedHardware): a push on the payload's swing at the next advance.
  void requestSwingImpulse(Coord axis, double delta_rad_per_s) override {
    crane_.requestSwingImpulse(axis, delta_rad_per_s);
  }
  /// The true simulated state (loop thread, or while the loop is not running).
  CraneState trueState() const override { return crane_.state(); }
  /// The simulated crane itself (its configuration now), while the loop is not running.
  const SimulatedCrane& crane() const { return crane_; }
  void setPayloadMassScale(double scale) override { crane_.setPayloadMassScale(scale); }
  void setFriction(bool on) override { crane_.setFriction(on); }
  void restoreConfiguredPlant() override { crane_.restoreConfiguredPlant(); }
  SimulatedCraneConfig craneConfig() const override { return crane_.config(); }

  /// ControllerStateIntegration, with ideal sensing only: z is integrated with the plant.
  bool integratesControllerState() const override { return config_.ideal_sensing; }
  void integrateControllerState(const Controller& controller, const ReferenceGenerator& reference,
                                const ControllerStateVector& z) override {
    if (config_.ideal_sensing) crane_.integrateControllerState(controller, reference, z, plant_t_);
  }
  void stopIntegratingControllerState() override { crane_.stopIntegratingControllerState(); }
  bool integratedControllerState(ControllerStateVector* z) const override {
    return config_.ideal_sensing && crane_.integratedControllerState(z);
  }

 private:
  /// Advances the crane to loop time t, dt after the previous step. A t before the crane's
  /// own time means a new loop clock: the crane continues from where it is.
  void advanceTo(double t, double dt);

  SimulatorConfig config_;
  SimulatedCrane crane_;
  double plant_t_ = 0.0;  ///< loop time the crane is at
  std::uint32_t sequence_ = 0;
};

}  // namespace cranelab

#pragma once
// What a backend that is a simulation offers beyond the hardware interface: pushing the
// payload and reading the true state. A capability, found with dynamic_cast on the
// HardwareInterface the backend factory returned (nullptr for real hardware), so the
// code that owns a backend never names a concrete backend class.
#include "dynamics/types.h"
#include "sim/simulated_crane.h"

namespace cranelab {

class SimulatedHardware {
 public:
  virtual ~SimulatedHardware() = default;
  /// Any thread: adds delta (rad/s) to alpha' (axis kAlpha) or beta' (kBeta) at the next
  /// step, as if the payload were struck.
  virtual void requestSwingImpulse(Coord axis, double delta_rad_per_s) = 0;
  /// The true simulated state; only while the loop is not running (or from its thread).
  virtual CraneState trueState() const = 0;
  /// Loop thread (an experiment's payload and friction steps): the simulated plant from
  /// the next step on, with the payload's mass and inertia `scale` x nominal, or with or
  /// without friction; the state goes on as it is. Rebuilds the plant (allocates): a
  /// simulation's liberty, never a real crane's.
  virtual void setPayloadMassScale(double scale) = 0;
  virtual void setFriction(bool on) = 0;
  /// Loop thread: the payload and friction the simulation was configured with, again.
  virtual void restoreConfiguredPlant() = 0;
  /// The simulated crane's configuration now (payload and friction as last set): what the
  /// loop's ghost crane (ghost_run.h) is made of. Loop thread, or while it is not running.
  virtual SimulatedCraneConfig craneConfig() const = 0;
};

/// The simulation behind a backend, or nullptr if it drives real hardware.
template <typename Backend>
SimulatedHardware* simulatedHardware(Backend* backend) {
  return dynamic_cast<SimulatedHardware*>(backend);
}

}  // namespace cranelab

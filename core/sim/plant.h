#pragma once
// The simulated crane: a plant model, optional friction and the drives.
// Used by the closed-loop simulation and by the simulator backend.
#include <memory>

#include "dynamics/actuator.h"
#include "dynamics/plant_model.h"
#include "dynamics/stiction.h"

namespace cranelab {

/// What the controller hands to the drives, held constant over one step.
struct HeldInput {
  Vec2 force = Vec2::Zero();  ///< ideal mode: applied as is
  Vec2 duty = Vec2::Zero();   ///< PWM mode: force = a U - b q_a'
};

struct PlantConfig {
  ModelKind model = ModelKind::kPaper;
  bool friction = true;
  ActuatorMode actuator = ActuatorMode::kIdeal;
};

class Plant {
 public:
  Plant(const PlantConfig& config, const CraneParameters& params);

  /// Generalised force [F_x, F_theta] the drives apply at actuated velocity qd_a.
  Vec2 appliedForce(const HeldInput& in, const Vec2& qd_a) const;
  /// q'' at the state under the held input; the `stuck` axes are held at rest.
  Vec4 acceleration(const CraneState& x, const HeldInput& in, const StuckAxes& stuck = {}) const;
  /// Actuated axes that static friction holds over a step of h seconds from `start`,
  /// given where the step ends without holding (`free_end`). Candidates are the axes at
  /// rest, those whose velocity changed sign, and those that the deceleration at the
  /// start would stop within the step (RK4's stages straddle the stop and can end with
  /// the wrong sign of velocity). A candidate is held if its holding force is at most mu.
  /// None when friction is off.
  StuckAxes stuckAxes(const CraneState& start, const CraneState& free_end, const HeldInput& in,
                      double h) const;
  /// `x` with the stuck axes' velocities set to zero.
  static CraneState atRest(CraneState x, const StuckAxes& stuck);
  /// Duty and force to hold for a controller demand at the current state.
  HeldInput holdDemand(const Vec2& demand, const CraneState& x) const;
  /// Advance the mechanical state by one RK4 step of h seconds, with stick-slip friction.
  CraneState step(const CraneState& x, const HeldInput& in, double h) const;

  const PlantModel& model() const { return *model_; }
  const Actuators& actuators() const { return actuators_; }
  const PlantConfig& config() const { return config_; }

 private:
  PlantConfig config_;
  std::unique_ptr<PlantModel> model_;
  Actuators actuators_;
};

}  // namespace cranelab

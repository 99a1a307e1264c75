#pragma once
// DC drives of eqs. (2)-(3): force = a U - b q' with PWM duty U in [-1, 1],
//   a = eta Kg km G / (R r),   b = eta Kg^2 km^2 / (R r^2)   (r = 1 for the jib).
#include <string_view>

#include "dynamics/crane_parameters.h"
#include "dynamics/types.h"

namespace cranelab {

enum class ActuatorMode {
  kIdeal,  ///< the controller's force/torque is applied as is
  kPwm     ///< demand -> duty U (saturated, held over the step) -> eqs. (2)-(3)
};
bool parseActuatorMode(std::string_view text, ActuatorMode* out);

struct DriveConstants {
  double force_per_duty = 0.0;    ///< a: N (or N m) per unit duty
  double back_emf_damping = 0.0;  ///< b: N s/m (or N m s/rad)
};

DriveConstants driveConstants(const MotorParameters& m);

/// The two drives of the crane: x (trolley) and theta (jib).
class Actuators {
 public:
  explicit Actuators(const CraneParameters& p);
  /// Duty that produces `demand` at the given actuated velocity, saturated to [-1, 1].
  Vec2 dutyFor(const Vec2& demand, const Vec2& qd_a) const;
  /// Generalised force of eqs. (2)-(3) for a duty at the given velocity.
  Vec2 forceFor(const Vec2& duty, const Vec2& qd_a) const;
  const DriveConstants& x() const { return x_; }
  const DriveConstants& theta() const { return theta_; }

 private:
  DriveConstants x_, theta_;
};

}  // namespace cranelab

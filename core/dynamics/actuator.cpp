#include "dynamics/actuator.h"

#include <algorithm>

namespace cranelab {

bool parseActuatorMode(std::string_view text, ActuatorMode* out) {
  if (text == "ideal") {
    *out = ActuatorMode::kIdeal;
    return true;
  }
  if (text == "pwm") {
    *out = ActuatorMode::kPwm;
    return true;
  }
  return false;
}

DriveConstants driveConstants(const MotorParameters& m) {
  const double r = m.pulley_radius_m;
  const double rk =
      m.efficiency * m.gear_ratio * m.torque_constant_Nm_per_A / m.armature_resistance_ohm;
  return {rk * m.amplifier_gain / r, rk * m.gear_ratio * m.torque_constant_Nm_per_A / (r * r)};
}

Actuators::Actuators(const CraneParameters& p)
    : x_(driveConstants(p.motor_x)), theta_(driveConstants(p.motor_theta)) {}

Vec2 Actuators::dutyFor(const Vec2& demand, const Vec2& qd_a) const {
  const double ux = (demand[0] + x_.back_emf_damping * qd_a[0]) / x_.force_per_duty;
  const double ut = (demand[1] + theta_.back_emf_damping * qd_a[1]) / theta_.force_per_duty;
  return {std::clamp(ux, -1.0, 1.0), std::clamp(ut, -1.0, 1.0)};
}

Vec2 Actuators::forceFor(const Vec2& duty, const Vec2& qd_a) const {
  return {x_.force_per_duty * duty[0] - x_.back_emf_damping * qd_a[0],
          theta_.force_per_duty * duty[1] - theta_.back_emf_damping * qd_a[1]};
}

}  // namespace cranelab

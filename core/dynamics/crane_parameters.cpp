#include "dynamics/crane_parameters.h"

#include <cmath>

namespace cranelab {
namespace {
bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}
bool nonNegative(double v) {
  return std::isfinite(v) && v >= 0.0;
}

const char* validateMotor(const MotorParameters& m, bool x_axis) {
  if (!positive(m.gear_ratio))
    return x_axis ? "motor_x.gear_ratio must be > 0" : "motor_theta.gear_ratio must be > 0";
  if (!positive(m.efficiency) || m.efficiency > 1.0)
    return x_axis ? "motor_x.efficiency must be in (0, 1]"
                  : "motor_theta.efficiency must be in (0, 1]";
  if (!positive(m.torque_constant_Nm_per_A))
    return x_axis ? "motor_x.torque_constant_Nm_per_A must be > 0"
                  : "motor_theta.torque_constant_Nm_per_A must be > 0";
  if (!positive(m.pulley_radius_m))
    return x_axis ? "motor_x.pulley_radius_m must be > 0"
                  : "motor_theta.pulley_radius_m must be > 0";
  if (!positive(m.armature_resistance_ohm))
    return x_axis ? "motor_x.armature_resistance_ohm must be > 0"
                  : "motor_theta.armature_resistance_ohm must be > 0";
  if (!positive(m.amplifier_gain))
    return x_axis ? "motor_x.amplifier_gain must be > 0" : "motor_theta.amplifier_gain must be > 0";
  return "";
}
}  // namespace

const char* validateParameters(const CraneParameters& p) {
  if (!positive(p.trolley_mass_kg)) return "trolley_mass_kg must be a number > 0";
  if (!positive(p.payload_mass_kg)) return "payload_mass_kg must be a number > 0";
  if (!positive(p.jib_inertia_kgm2)) return "jib_inertia_kgm2 must be a number > 0";
  if (!nonNegative(p.payload_inertia_kgm2)) return "payload_inertia_kgm2 must be a number >= 0";
  if (!positive(p.cable_length_m)) return "cable_length_m must be a number > 0";
  if (!positive(p.gravity_m_per_s2)) return "gravity_m_per_s2 must be a number > 0";
  if (!nonNegative(p.viscous_x_Ns_per_m)) return "viscous_x_Ns_per_m must be a number >= 0";
  if (!nonNegative(p.viscous_theta_Nms_per_rad))
    return "viscous_theta_Nms_per_rad must be a number >= 0";
  if (!nonNegative(p.viscous_alpha_Nms_per_rad))
    return "viscous_alpha_Nms_per_rad must be a number >= 0";
  if (!nonNegative(p.viscous_beta_Nms_per_rad))
    return "viscous_beta_Nms_per_rad must be a number >= 0";
  if (!nonNegative(p.coulomb_x_N)) return "coulomb_x_N must be a number >= 0";
  if (!nonNegative(p.coulomb_theta_Nm)) return "coulomb_theta_Nm must be a number >= 0";
  if (const char* e = validateMotor(p.motor_x, true); *e) return e;
  return validateMotor(p.motor_theta, false);
}

}  // namespace cranelab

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

std::string validateMotor(const MotorParameters& m, const std::string& prefix) {
  if (!positive(m.gear_ratio)) return prefix + "gear_ratio must be a number > 0";
  if (!positive(m.efficiency) || m.efficiency > 1.0) return prefix + "efficiency must be in (0, 1]";
  if (!positive(m.torque_constant_Nm_per_A))
    return prefix + "torque_constant_Nm_per_A must be a number > 0";
  if (!positive(m.pulley_radius_m)) return prefix + "pulley_radius_m must be a number > 0";
  if (!positive(m.armature_resistance_ohm))
    return prefix + "armature_resistance_ohm must be a number > 0";
  if (!positive(m.amplifier_gain)) return prefix + "amplifier_gain must be a number > 0";
  return {};
}
}  // namespace

std::string validateParameters(const CraneParameters& p) {
  struct Check {
    double value;
    bool zero_allowed;
    const char* name;
  };
  const Check checks[] = {
      {p.trolley_mass_kg, false, "trolley_mass_kg"},
      {p.payload_mass_kg, false, "payload_mass_kg"},
      {p.jib_inertia_kgm2, false, "jib_inertia_kgm2"},
      {p.payload_inertia_kgm2, true, "payload_inertia_kgm2"},
      {p.cable_length_m, false, "cable_length_m"},
      {p.gravity_m_per_s2, false, "gravity_m_per_s2"},
      {p.viscous_x_Ns_per_m, true, "viscous_x_Ns_per_m"},
      {p.viscous_theta_Nms_per_rad, true, "viscous_theta_Nms_per_rad"},
      {p.viscous_alpha_Nms_per_rad, true, "viscous_alpha_Nms_per_rad"},
      {p.viscous_beta_Nms_per_rad, true, "viscous_beta_Nms_per_rad"},
      {p.coulomb_x_N, true, "coulomb_x_N"},
      {p.coulomb_theta_Nm, true, "coulomb_theta_Nm"},
  };
  for (const Check& c : checks) {
    if (c.zero_allowed && !nonNegative(c.value))
      return std::string(c.name) + " must be a number >= 0";
    if (!c.zero_allowed && !positive(c.value)) return std::string(c.name) + " must be a number > 0";
  }
  if (std::string e = validateMotor(p.motor_x, "motor_x."); !e.empty()) return e;
  return validateMotor(p.motor_theta, "motor_theta.");
}

}  // namespace cranelab

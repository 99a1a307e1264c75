#pragma once
// Physical parameters of the laboratory tower crane (paper, Tables 1 and 2).
// Table 2 is garbled in the paper; the values and the decisions behind them are
// recorded in docs/model.md. Units are part of every name.
#include <string>

namespace cranelab {

/// One DC motor with gearbox and amplifier (Table 1), used by eqs. (2)-(3).
struct MotorParameters {
  double gear_ratio = 1.0;
  double efficiency = 1.0;
  double torque_constant_Nm_per_A = 1.0;
  /// Pulley radius for the trolley drive; 1 for the jib (no pulley: torque out).
  double pulley_radius_m = 1.0;
  double armature_resistance_ohm = 1.0;
  double amplifier_gain = 1.0;
};

struct CraneParameters {
  double trolley_mass_kg = 0.7;               // m1
  double payload_mass_kg = 0.32;              // m2
  double jib_inertia_kgm2 = 4.0;              // J1
  double payload_inertia_kgm2 = 0.02;         // J2
  double cable_length_m = 0.5;                // L
  double gravity_m_per_s2 = 9.81;             // g
  double viscous_x_Ns_per_m = 34.0;           // Bx
  double viscous_theta_Nms_per_rad = 18.0;    // Btheta
  double viscous_alpha_Nms_per_rad = 0.0015;  // Balpha
  double viscous_beta_Nms_per_rad = 0.0015;   // Bbeta
  double coulomb_x_N = 0.36;                  // mu_x
  double coulomb_theta_Nm = 0.9;              // mu_theta
  MotorParameters motor_x{76.84, 0.36, 0.032, 0.0375, 25.0, 15.0};
  MotorParameters motor_theta{275.0, 0.24, 0.0195, 1.0, 0.5, 12.0};
};

/// Returns an empty string when every parameter is physically meaningful,
/// otherwise the name of the first offending field and the expected form.
std::string validateParameters(const CraneParameters& p);

}  // namespace cranelab

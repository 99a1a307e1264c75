#pragma once
// Stability analysis of a gain set (paper, Section 3.3).
//  * The sufficient conditions of eq. (35), each with its two sides.
//  * The closed-loop dynamics on the sliding surface (eqs. 27-31), linearised
//    numerically about the set-point, and the eigenvalues of that matrix
//    (eq. 32). The verdict comes from the eigenvalues: eq. (35) is necessary
//    but not sufficient.
// State of the surface dynamics: [q_u, q_u', int(e_a), e_a] (ISMC, 8 states) or
// [q_u, q_u', e_a] (SMC, 6 states). On s = 0 the actuated velocity follows from
// the surface; the accelerations solve  q_a'' + alpha q_u'' = r  (s' = 0) together
// with the unactuated rows of the plant, including the swing's viscous friction.
#include <array>
#include <complex>

#include "control/gains.h"
#include "dynamics/plant_model.h"

namespace cranelab {

struct ConditionCheck {
  const char*
      description;  ///< the inequality as printed, e.g. "L^2 l11 m2 + Ba + l11 J2 > l31 L m2"
  double lhs = 0.0;
  double rhs = 0.0;
  bool pass = false;
};

struct StabilityReport {
  std::array<ConditionCheck, 4> conditions{};
  bool conditions_pass = false;
  int dimension = 0;  ///< 8 for ISMC, 6 for SMC
  std::array<std::complex<double>, 8> eigenvalues{};
  double max_real_part = 0.0;
  bool hurwitz = false;  ///< the verdict: every eigenvalue strictly in the left half plane
};

/// Jacobian (eq. 32) of the sliding-surface dynamics at the set-point, in the ISMC state
/// order [q_u, q_u', int(e_a), e_a]; for SMC the int(e_a) rows/columns are zero.
Eigen::Matrix<double, 8, 8> linearisedSurfaceDynamics(const PlantModel& model,
                                                      const SlidingGains& gains,
                                                      ControllerType type, double x_d_m);

/// Analyse `gains` for `type` on `model` about the set-point x_d (theta_d does not enter).
StabilityReport analyseStability(const PlantModel& model, const SlidingGains& gains,
                                 ControllerType type, double x_d_m);

}  // namespace cranelab

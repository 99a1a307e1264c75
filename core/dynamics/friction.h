#pragma once
// Friction of eq. (1): viscous B q' on all four coordinates, Coulomb mu sgn(q')
// on x and theta. sgn(0) = 0 and there is no smoothing, as in the paper.
#include <string_view>

#include "dynamics/crane_parameters.h"
#include "dynamics/types.h"

namespace cranelab {

/// How the plant treats friction. The paper's eq. (1) is kCoulomb; kStickSlip adds the
/// set-valued sgn at rest (static hold, stiction.h), which the GUI's simulator needs so
/// that a force below mu does not creep a resting axis (docs/model.md, "Friction").
enum class FrictionMode {
  kOff,       ///< no friction at all (B = mu = 0)
  kCoulomb,   ///< eq. (1) exactly: B q' + mu sgn(q'), sgn(0) = 0, no static hold
  kStickSlip  ///< eq. (1) while sliding, plus the static hold of a resting axis
};

/// Parses "off" / "coulomb" / "stick-slip", and "on" as the default stick-slip (the
/// historical meaning of --friction on); returns false on anything else.
bool parseFrictionMode(std::string_view text, FrictionMode* out);
/// "off", "coulomb" or "stick-slip".
std::string_view frictionModeName(FrictionMode mode);

/// Sign with sgn(0) = 0.
inline double sgn(double v) {
  return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
}

/// B q' + mu sgn(q') of eq. (1), the same for kCoulomb and for a sliding axis under
/// kStickSlip. Inline: a held step's stages use only the swing rows, which the compiler
/// then computes alone.
inline Vec4 frictionForces(const CraneParameters& p, const Vec4& qd) {
  Vec4 f;
  f[kX] = p.viscous_x_Ns_per_m * qd[kX] + p.coulomb_x_N * sgn(qd[kX]);
  f[kTheta] = p.viscous_theta_Nms_per_rad * qd[kTheta] + p.coulomb_theta_Nm * sgn(qd[kTheta]);
  f[kAlpha] = p.viscous_alpha_Nms_per_rad * qd[kAlpha];
  f[kBeta] = p.viscous_beta_Nms_per_rad * qd[kBeta];
  return f;
}

}  // namespace cranelab

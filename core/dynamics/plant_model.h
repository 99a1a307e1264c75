#pragma once
// The crane's rigid-body dynamics  M(q) q'' + C(q, q') + G(q) + F(q') = u,
// q = [x, theta, alpha, beta], u = [F_x, F_theta, 0, 0].
// A PlantModel gives M, C and G; friction F is separate (friction.h) because the
// controllers' nominal model never contains it (paper, Section 4.1).
#include <memory>
#include <string_view>

#include "dynamics/crane_parameters.h"
#include "dynamics/types.h"

namespace cranelab {

enum class ModelKind { kPaper, kLagrange };

/// sin and cos of the swing angles alpha and beta. M, C and G all use them; terms()
/// evaluates them once per state (libm's sin and cos were a fifth of a simulation step).
struct SwingTrig {
  double sa, ca, sb, cb;
};
SwingTrig swingTrig(const Vec4& q);

/// cos(2 alpha) and cos(2 beta), which the paper's m11 is printed with.
struct DoubleAngleCos {
  double c2a, c2b;
};
DoubleAngleCos doubleAngleCos(const Vec4& q);

/// M(q), C(q, q') and G(q) at one state.
struct RigidBodyTerms {
  Mat4 M;
  Vec4 C;
  Vec4 G;
};

/// The swing rows (alpha, beta) of M, C and G. When both actuated axes are held at rest
/// their rows of M q'' = rhs are replaced by q''_x = q''_theta = 0 (stiction.h), so q''
/// needs only these rows: what a crane standing still costs per evaluation.
struct SwingRows {
  Eigen::Matrix<double, 2, 4> M;
  Vec2 C;
  Vec2 G;
};

/// Parses "paper" / "lagrange"; returns false on anything else.
bool parseModelKind(std::string_view text, ModelKind* out);
std::string_view modelKindName(ModelKind kind);

class PlantModel {
 public:
  explicit PlantModel(const CraneParameters& params) : params_(params) {}
  virtual ~PlantModel() = default;
  PlantModel(const PlantModel&) = delete;
  PlantModel& operator=(const PlantModel&) = delete;

  /// Inertia matrix M(q). Symmetric for the Lagrange model only.
  virtual Mat4 massMatrix(const Vec4& q) const = 0;
  /// Coriolis and centripetal vector C(q, q').
  virtual Vec4 coriolis(const Vec4& q, const Vec4& qd) const = 0;
  /// Gravity vector G(q) = dV/dq.
  Vec4 gravity(const Vec4& q) const { return gravity(swingTrig(q)); }
  /// M, C and G from one evaluation of the swing angles' sin and cos: what one evaluation
  /// of the dynamics needs (forwardDynamics, reduceDynamics). Bit for bit the values of
  /// massMatrix(), coriolis() and gravity(): the same expressions on the same sin and cos
  /// (tests/core/rigid_body_terms_test.cpp), so a simulation's output does not change.
  virtual RigidBodyTerms terms(const Vec4& q, const Vec4& qd) const = 0;
  /// Rows alpha and beta of terms(), bit for bit (tests/core/rigid_body_terms_test.cpp).
  /// The default takes them from terms(); a model overrides it to skip the other rows.
  virtual SwingRows swingRows(const Vec4& q, const Vec4& qd) const;
  /// Potential energy V(q) = -m2 g L cos(alpha) cos(beta).
  double potentialEnergy(const Vec4& q) const;
  virtual ModelKind kind() const = 0;

  const CraneParameters& parameters() const { return params_; }

 protected:
  Vec4 gravity(const SwingTrig& t) const;

 private:
  CraneParameters params_;
};

std::unique_ptr<PlantModel> makePlantModel(ModelKind kind, const CraneParameters& params);

}  // namespace cranelab

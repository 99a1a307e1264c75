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
  Vec4 gravity(const Vec4& q) const;
  /// Potential energy V(q) = -m2 g L cos(alpha) cos(beta).
  double potentialEnergy(const Vec4& q) const;
  virtual ModelKind kind() const = 0;

  const CraneParameters& parameters() const { return params_; }

 private:
  CraneParameters params_;
};

std::unique_ptr<PlantModel> makePlantModel(ModelKind kind, const CraneParameters& params);

}  // namespace cranelab

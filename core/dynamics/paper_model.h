#pragma once
// The model of the paper's Appendix 1 exactly as printed: an asymmetric M
// (m13 = 0 while m31 = L m2 cos(alpha)), no m12/m23 coupling and reduced
// Coriolis terms. It does not conserve energy; see docs/model.md.
#include "dynamics/plant_model.h"

namespace cranelab {

class PaperModel final : public PlantModel {
 public:
  using PlantModel::PlantModel;
  Mat4 massMatrix(const Vec4& q) const override { return massMatrix(q, swingTrig(q)); }
  Vec4 coriolis(const Vec4& q, const Vec4& qd) const override {
    return coriolis(q, qd, swingTrig(q));
  }
  RigidBodyTerms terms(const Vec4& q, const Vec4& qd) const override;
  /// Rows alpha and beta without m11 (whose two cosines of 2 alpha, 2 beta cost as much as
  /// the swing angles' sin and cos).
  SwingRows swingRows(const Vec4& q, const Vec4& qd) const override;
  ModelKind kind() const override { return ModelKind::kPaper; }

 private:
  Mat4 massMatrix(const Vec4& q, const SwingTrig& t) const;
  Vec4 coriolis(const Vec4& q, const Vec4& qd, const SwingTrig& t) const;
};

}  // namespace cranelab

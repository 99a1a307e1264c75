#include "dynamics/plant_model.h"

#include <bit>
#include <cmath>
#include <cstdint>

#include "dynamics/lagrange_model.h"
#include "dynamics/paper_model.h"

namespace cranelab {

bool parseModelKind(std::string_view text, ModelKind* out) {
  if (text == "paper") {
    *out = ModelKind::kPaper;
    return true;
  }
  if (text == "lagrange") {
    *out = ModelKind::kLagrange;
    return true;
  }
  return false;
}

std::string_view modelKindName(ModelKind kind) {
  return kind == ModelKind::kPaper ? "paper" : "lagrange";
}

SwingRows PlantModel::swingRows(const Vec4& q, const Vec4& qd) const {
  const RigidBodyTerms t = terms(q, qd);
  return {t.M.bottomRows<2>(), t.C.tail<2>(), t.G.tail<2>()};
}

double PlantModel::potentialEnergy(const Vec4& q) const {
  const double mgl = params_.payload_mass_kg * params_.gravity_m_per_s2 * params_.cable_length_m;
  return -mgl * std::cos(q[kAlpha]) * std::cos(q[kBeta]);
}

std::unique_ptr<PlantModel> makePlantModel(ModelKind kind, const CraneParameters& params) {
  if (kind == ModelKind::kPaper) return std::make_unique<PaperModel>(params);
  return std::make_unique<LagrangeModel>(params);
}

}  // namespace cranelab

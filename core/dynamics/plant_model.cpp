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

namespace {
/// A one-entry memo of a function of the swing angles, per thread, keyed on the angles'
/// bits (not on ==: sin(-0) is -0, and a NaN must not match itself). One state is evaluated
/// several times in a step: by the controller's nominal model at the measured state, then
/// by the plant's stick-slip check (and the free step's first stage) at the same state, so
/// the memo returns the very values the libm calls would, without making them again.
template <typename Value, typename Compute>
Value memoised(const Vec4& q, const Compute& compute) {
  struct Memo {
    bool valid = false;
    std::uint64_t alpha = 0, beta = 0;
    Value value{};
  };
  thread_local Memo memo;
  const auto alpha = std::bit_cast<std::uint64_t>(q[kAlpha]);
  const auto beta = std::bit_cast<std::uint64_t>(q[kBeta]);
  if (!memo.valid || memo.alpha != alpha || memo.beta != beta)
    memo = {true, alpha, beta, compute(q[kAlpha], q[kBeta])};
  return memo.value;
}
}  // namespace

SwingTrig swingTrig(const Vec4& q) {
  // GCC turns each sin/cos pair into one sincos call; glibc's sincos gives the same bits as
  // its sin and cos (checked in tests/core/rigid_body_terms_test.cpp).
  return memoised<SwingTrig>(q, [](double a, double b) {
    return SwingTrig{std::sin(a), std::cos(a), std::sin(b), std::cos(b)};
  });
}

DoubleAngleCos doubleAngleCos(const Vec4& q) {
  return memoised<DoubleAngleCos>(q, [](double a, double b) {
    return DoubleAngleCos{std::cos(2.0 * a), std::cos(2.0 * b)};
  });
}

Vec4 PlantModel::gravity(const SwingTrig& t) const {
  const double mgl = params_.payload_mass_kg * params_.gravity_m_per_s2 * params_.cable_length_m;
  Vec4 g = Vec4::Zero();
  g[kAlpha] = mgl * t.cb * t.sa;  // Appendix 1, g1
  g[kBeta] = mgl * t.ca * t.sb;   // Appendix 1, g2
  return g;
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

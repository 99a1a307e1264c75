// Section 3.3: eq. (35) and the eigenvalues of the linearised surface dynamics.
#include <cmath>

#include <gtest/gtest.h>

#include "control/stability.h"

namespace cranelab {
namespace {

TEST(Stability, ShippedGainSetsPassEq35AndAreHurwitz) {
  for (ModelKind kind : {ModelKind::kPaper, ModelKind::kLagrange}) {
    const auto model = makePlantModel(kind, CraneParameters{});
    for (ControllerType type : {ControllerType::kSmc, ControllerType::kIsmc}) {
      const StabilityReport r = analyseStability(*model, defaultGains(type), type, 0.3);
      EXPECT_TRUE(r.conditions_pass);
      EXPECT_TRUE(r.hurwitz) << "max Re = " << r.max_real_part;
      EXPECT_EQ(r.dimension, type == ControllerType::kIsmc ? 8 : 6);
      for (int i = 0; i < r.dimension; ++i) EXPECT_LT(r.eigenvalues[i].real(), 0.0);
    }
  }
}

// eq. (35) is necessary but not sufficient: this set satisfies it and is unstable.
TEST(Stability, Eq35PassesButTheEigenvaluesSayUnstable) {
  const auto model = makePlantModel(ModelKind::kPaper, CraneParameters{});
  SlidingGains g;
  g.lambda1 = {1, 1};
  g.lambda2 = {1, 1};
  g.lambda3 = {0.6, 0.6};
  g.alpha = {0, 0};
  const StabilityReport r = analyseStability(*model, g, ControllerType::kIsmc, 0.3);
  EXPECT_TRUE(r.conditions_pass);
  EXPECT_FALSE(r.hurwitz);
  EXPECT_GT(r.max_real_part, 0.0);
}

TEST(Stability, Eq35ConditionsReportBothSides) {
  const CraneParameters p;
  const auto model = makePlantModel(ModelKind::kPaper, p);
  SlidingGains g = defaultGains(ControllerType::kIsmc);
  g.alpha[0] = 0.7;  // L^2 m2 + J2 = 0.1 < 0.7 * L m2 = 0.112
  const StabilityReport r = analyseStability(*model, g, ControllerType::kIsmc, 0.3);
  EXPECT_FALSE(r.conditions_pass);
  EXPECT_FALSE(r.conditions[2].pass);
  EXPECT_NEAR(r.conditions[2].lhs, 0.25 * 0.32 + 0.02, 1e-12);
  EXPECT_NEAR(r.conditions[2].rhs, 0.7 * 0.5 * 0.32, 1e-12);
  EXPECT_TRUE(r.conditions[0].pass && r.conditions[1].pass && r.conditions[3].pass);
}

// The numeric linearisation reproduces the paper's closed forms a11 ... a42 (eq. 32).
TEST(Stability, NumericLinearisationMatchesThePapersEntries) {
  const CraneParameters p;
  const double L = p.cable_length_m, m2 = p.payload_mass_kg, J2 = p.payload_inertia_kgm2,
               g0 = p.gravity_m_per_s2, xd = 0.3;
  const SlidingGains k = defaultGains(ControllerType::kIsmc);
  const auto model = makePlantModel(ModelKind::kPaper, p);
  const auto A = linearisedSurfaceDynamics(*model, k, ControllerType::kIsmc, xd);
  const double dx = m2 * L * (L - k.alpha[0]) + J2;
  const double dt = J2 + L * L * m2 - L * xd * k.alpha[1] * m2;
  // Row 2 (alpha'') and row 3 (beta''); columns [qu, qu', int e, e].
  EXPECT_NEAR(A(2, 0), -(L * m2 * (g0 + k.lambda1[0] * k.lambda3[0])) / dx, 1e-5);
  EXPECT_NEAR(
      A(2, 2),
      -(p.viscous_alpha_Nms_per_rad - L * k.lambda3[0] * m2 + L * k.alpha[0] * k.lambda1[0] * m2) /
          dx,
      1e-5);
  EXPECT_NEAR(A(2, 4), -(L * k.lambda1[0] * k.lambda2[0] * m2) / dx, 1e-5);
  EXPECT_NEAR(A(2, 6), L * m2 * (-k.lambda1[0] * k.lambda1[0] + k.lambda2[0]) / dx, 1e-5);
  EXPECT_NEAR(A(3, 1), -(L * m2 * (g0 + xd * k.lambda1[1] * k.lambda3[1])) / dt, 1e-5);
  EXPECT_NEAR(A(3, 3),
              -(p.viscous_beta_Nms_per_rad - L * xd * k.lambda3[1] * m2 +
                L * xd * k.alpha[1] * k.lambda1[1] * m2) /
                  dt,
              1e-5);
  EXPECT_NEAR(A(3, 5), -(L * k.lambda1[1] * k.lambda2[1] * m2 * xd) / dt, 1e-5);
  EXPECT_NEAR(A(3, 7), L * m2 * xd * (-k.lambda1[1] * k.lambda1[1] + k.lambda2[1]) / dt, 1e-5);
  // Bottom block row of eq. (32): [-l3, -alpha, -l2, -l1] on the e_a rows.
  EXPECT_NEAR(A(6, 0), -k.lambda3[0], 1e-6);
  EXPECT_NEAR(A(6, 2), -k.alpha[0], 1e-6);
  EXPECT_NEAR(A(6, 4), -k.lambda2[0], 1e-6);
  EXPECT_NEAR(A(6, 6), -k.lambda1[0], 1e-6);
}

}  // namespace
}  // namespace cranelab

// Section 3.3: eq. (35) and the eigenvalues of the linearised surface dynamics; the whole
// closed loop inside the boundary layer, and whether the sampled loop can hold the layer
// (docs/control.md).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "control/reduced_dynamics.h"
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

ControllerConfig shipped(ControllerType type, double epsilon) {
  ControllerConfig c;
  c.type = type;
  c.gains = defaultGains(type);
  c.epsilon = epsilon;
  return c;
}

bool containsEigenvalue(const std::complex<double>* e, int n, std::complex<double> v, double tol) {
  for (int i = 0; i < n; ++i)
    if (std::abs(e[i] - v) <= tol * std::max(1.0, std::abs(v))) return true;
  return false;
}

// Item 3 of issue 9: inside the layer sat(s, eps) = s/eps, so the closed loop is linear in
// s; with the plant equal to the nominal model (no friction) it is exactly the motion on
// the surface plus the reaching s' = -(K/eps) s of each axis.
TEST(ClosedLoop, IsTheSurfaceDynamicsPlusTheReachingInsideTheLayer) {
  CraneParameters p;
  p.viscous_x_Ns_per_m = p.viscous_theta_Nms_per_rad = 0.0;
  p.viscous_alpha_Nms_per_rad = p.viscous_beta_Nms_per_rad = 0.0;
  const auto model = makePlantModel(ModelKind::kPaper, p);
  for (ControllerType type : {ControllerType::kSmc, ControllerType::kIsmc}) {
    const ControllerConfig c = shipped(type, 0.5);
    const LoopReport r = analyseLoop(*model, c, Vec2(0.3, 2.356));
    ASSERT_TRUE(r.closed.applicable);
    EXPECT_EQ(r.closed.dimension, type == ControllerType::kIsmc ? 10 : 8);
    for (int i = 0; i < r.surface.dimension; ++i)
      EXPECT_TRUE(containsEigenvalue(r.closed.eigenvalues.data(), r.closed.dimension,
                                     r.surface.eigenvalues[i], 1e-4))
          << "surface eigenvalue " << r.surface.eigenvalues[i] << " missing";
    for (int axis = 0; axis < 2; ++axis)
      EXPECT_TRUE(containsEigenvalue(r.closed.eigenvalues.data(), r.closed.dimension,
                                     -c.gains.K[axis] / c.epsilon, 1e-4))
          << "reaching eigenvalue -K/eps of axis " << axis << " missing";
    EXPECT_EQ(r.stable(), r.closed.hurwitz);
  }
}

TEST(ClosedLoop, DoesNotApplyToTheSignFunction) {
  const auto model = makePlantModel(ModelKind::kPaper, CraneParameters{});
  const LoopReport r = analyseLoop(*model, shipped(ControllerType::kIsmc, 0.0), Vec2(0.3, 2.356));
  EXPECT_FALSE(r.closed.applicable);
  EXPECT_FALSE(r.layer.applicable);
  EXPECT_EQ(r.stable(), r.surface.hurwitz);  // the verdict falls back to the surface
  // ISMC's K is small: the sign function chatters by a few N, within the drives.
  EXPECT_TRUE(r.layer.holds);
  // SMC's K through A^-1 is beyond both drives: chattering at full duty.
  const LoopReport smc = analyseLoop(*model, shipped(ControllerType::kSmc, 0.0), Vec2(0.5, 0));
  EXPECT_FALSE(smc.layer.axis[1].count_ok);
  EXPECT_TRUE(smc.warning());
}

TEST(ClosedLoop, ASingularLawIsUnstableNotAnalysed) {
  const CraneParameters p;
  const auto model = makePlantModel(ModelKind::kPaper, p);
  ControllerConfig c = shipped(ControllerType::kIsmc, 2.0);
  // alpha_x = m33 / m31 makes the decoupling matrix singular at zero swing.
  c.gains.alpha[0] =
      (p.payload_inertia_kgm2 + p.cable_length_m * p.cable_length_m * p.payload_mass_kg) /
      (p.cable_length_m * p.payload_mass_kg);
  const LoopReport r = analyseLoop(*model, c, Vec2(0.3, 0));
  EXPECT_EQ(r.law_status, ControlStatus::kSingularDecoupling);
  EXPECT_FALSE(r.stable());
  EXPECT_TRUE(r.warning());
}

// The issue's run: SMC, eps = 0.05, x_d 0.5 m, theta_d -45 deg chattered, swung up and hit
// the 30 deg swing fault while the old indicator said "STABLE". The continuous loop is
// indeed stable; the sampled loop is not, and one beta count saturates the jib drive.
TEST(LayerHold, WarnsForTheIssuesNarrowSmcLayer) {
  const auto model = makePlantModel(ModelKind::kPaper, CraneParameters{});
  const LoopReport r =
      analyseLoop(*model, shipped(ControllerType::kSmc, 0.05), Vec2(0.5, -M_PI / 4));
  EXPECT_TRUE(r.closed.hurwitz);  // what the continuous linearisation alone would say
  EXPECT_FALSE(r.layer.holds);
  EXPECT_TRUE(r.warning());
  EXPECT_FALSE(r.layer.sampled_stable);
  EXPECT_GT(r.layer.growth_rate_per_s, 0.3);  // +0.59 1/s
  const AxisLayerCheck& jib = r.layer.axis[1];
  EXPECT_NEAR(jib.gain_per_s, 204.0, 1e-9);  // K/eps = 10.2 / 0.05
  EXPECT_LT(jib.gain_margin, 1.05);          // at the limit of oscillation (~1.0)
  EXPECT_FALSE(jib.margin_ok);
  EXPECT_FALSE(jib.count_ok);
  EXPECT_EQ(jib.count_encoder, kBeta);
  EXPECT_GT(jib.count_force, 6.0 * jib.drive_limit);  // ~214 N m against ~31 N m
  EXPECT_GT(jib.count_min_epsilon, 0.4);              // ~0.49 rad/s
}

TEST(LayerHold, ShippedSetsHoldTheLayerAtTheirEpsilons) {
  const auto model = makePlantModel(ModelKind::kPaper, CraneParameters{});
  for (ControllerType type : {ControllerType::kSmc, ControllerType::kIsmc})
    for (double eps : {2.0, 0.5})
      for (const Vec2& target : {Vec2(0.3, 3 * M_PI / 4), Vec2(0.5, -M_PI / 4)}) {
        const LoopReport r = analyseLoop(*model, shipped(type, eps), target);
        SCOPED_TRACE(std::string(controllerTypeName(type)) + " eps " + std::to_string(eps) +
                     " x_d " + std::to_string(target[0]));
        EXPECT_TRUE(r.closed.hurwitz) << "max Re " << r.closed.max_real_part;
        EXPECT_TRUE(r.layer.sampled_stable) << "rho " << r.layer.spectral_radius;
        for (const AxisLayerCheck& a : r.layer.axis) {
          EXPECT_GE(a.gain_margin, kRequiredGainMargin);
          EXPECT_LE(a.count_force, a.drive_limit);
        }
        EXPECT_TRUE(r.layer.holds);
        EXPECT_FALSE(r.warning());
      }
}

TEST(LayerHold, ExactVelocitiesGiveTheFirstOrderBound) {
  SampledLoopSpec exact;
  exact.estimator_bandwidth_hz.setZero();
  // s_{n+1} = (1 - k T) s_n is stable for k T < 2.
  EXPECT_NEAR(reachingCriticalGain(exact, {0, 0.5, 0.0, 0.0}), 2.0 / exact.period_s, 1e-3);
  // The estimator's lag lowers the bound by an order of magnitude.
  EXPECT_LT(reachingCriticalGain(SampledLoopSpec{}, {1, 0.8, 0.0, 0.0}), 0.2 / exact.period_s);
}

// The reaching bound is a reduced model: check it against the full linearised sampled loop
// (18 states), where the jib's reaching loop starts to oscillate.
TEST(LayerHold, CriticalGainMatchesTheOnsetInTheFullSampledLoop) {
  const auto model = makePlantModel(ModelKind::kPaper, CraneParameters{});
  ControllerConfig c = shipped(ControllerType::kIsmc, 0.05);
  const Vec2 target(0.3, 0.0);
  const double k_crit = analyseLoop(*model, c, target).layer.axis[1].critical_gain_per_s;
  c.gains.K[1] = 0.9 * k_crit * c.epsilon;
  EXPECT_LT(analyseLoop(*model, c, target).layer.spectral_radius, 1.0);
  c.gains.K[1] = 1.1 * k_crit * c.epsilon;
  EXPECT_GT(analyseLoop(*model, c, target).layer.spectral_radius, 1.0);
}

TEST(Stability, Eq35IsAlsoWrittenInReadableSymbols) {
  const auto model = makePlantModel(ModelKind::kPaper, CraneParameters{});
  const StabilityReport r =
      analyseStability(*model, defaultGains(ControllerType::kIsmc), ControllerType::kIsmc, 0.3);
  for (const ConditionCheck& c : r.conditions) {
    const std::string s = c.symbols;
    EXPECT_EQ(s.find('^'), std::string::npos) << s;
    EXPECT_NE(s.find("²"), std::string::npos) << s;
    EXPECT_NE(s.find("m₂"), std::string::npos) << s;
  }
  EXPECT_EQ(std::string(r.conditions[2].symbols), "L²·m₂ + J₂ > αx·L·m₂");
}

}  // namespace
}  // namespace cranelab

// Section 4.1 of the paper: friction in the plant only (the controllers' nominal
// model has none), x 0 -> 0.3 m, theta 0 -> 135 deg, 30 s, ode4 at 1 ms. The base runs are
// the study's matrix (core/analysis/paper_study.h, which `cranelab report` tabulates in
// docs/reproduction.md); the variations of K and of the model are local to this file.
#include <cmath>
#include <cstdio>
#include <set>

#include <gtest/gtest.h>
#include <Eigen/LU>

#include "analysis/metrics.h"
#include "analysis/paper_claims.h"
#include "analysis/paper_study.h"
#include "control/sliding_mode_plugin.h"
#include "sim/closed_loop_simulation.h"

namespace cranelab {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// Every run of the study's matrix, computed once.
const std::vector<StudyRun>& studyRuns() {
  static const std::vector<StudyRun> runs = [] {
    std::vector<StudyRun> r;
    for (const StudyScenario& s : paperStudyScenarios()) r.push_back(runStudyScenario(s));
    return r;
  }();
  return runs;
}

/// The study's run; stick-slip is the plant's default friction (`--friction on`).
const StudyRun& study(ControllerType type, double eps,
                      FrictionMode friction = FrictionMode::kStickSlip) {
  const std::string& id = studyScenario(type, eps, friction).id;
  for (const StudyRun& r : studyRuns())
    if (r.scenario.id == id) return r;
  throw std::out_of_range(id);
}

/// A variation of a run of the study: another model (plant and nominal model) or K; NaN in
/// K keeps the shipped gain of that axis.
struct Study {
  ControllerType type = ControllerType::kIsmc;
  double epsilon = 2.0;
  ModelKind model = ModelKind::kPaper;  ///< plant and nominal model
  FrictionMode friction = FrictionMode::kStickSlip;
  Vec2 K{NAN, NAN};
};

StudyRun simulate(const Study& v) {
  SimulationConfig c = studyConfig(studyScenario(v.type, v.epsilon, v.friction));
  ControllerConfig law = *slidingConfigOf(c.controller);
  for (int i = 0; i < 2; ++i)
    if (!std::isnan(v.K[i])) law.gains.K[i] = v.K[i];
  c.controller = slidingSettings(law);
  c.plant.model = v.model;
  c.nominal_model = v.model;
  StudyRun r;
  ClosedLoopSimulation sim(c);
  r.outcome = sim.run([&](const Sample& k) { r.samples.push_back(k); });
  r.metrics = computeMetrics(r.samples, actuated(c.initial.q), c.setpoint);
  r.final_error = actuated(r.samples.back().x.q) - c.setpoint;
  return r;
}

/// The decoupling matrix A = M1bar^-1 - alpha M2bar^-1 M21 M11^-1 of the ISMC law at rest at
/// q, written here from M alone (the controller's reduceDynamics is not used). A friction
/// force F on an actuated axis enters s' as -A F (docs/reproduction.md).
Mat2 decouplingAtRest(ModelKind kind, const Vec4& q) {
  const SlidingGains g = defaultGains(ControllerType::kIsmc);
  const Mat4 M = makePlantModel(kind, CraneParameters{})->massMatrix(q);
  const Mat2 M11 = M.topLeftCorner<2, 2>(), M12 = M.topRightCorner<2, 2>();
  const Mat2 M21 = M.bottomLeftCorner<2, 2>(), M22 = M.bottomRightCorner<2, 2>();
  const Mat2 M1bar = M11 - M12 * M22.inverse() * M21;
  const Mat2 M2bar = M22 - M21 * M11.inverse() * M12;
  return M1bar.inverse() - Mat2(g.alpha.asDiagonal()) * M2bar.inverse() * M21 * M11.inverse();
}

/// Where an ISMC axis at rest ends: the integral winds s into saturation, so the law's force
/// at rest is A^-1 (-lambda2 e + K) (approach from below); it balances mu where
/// lambda2 e = K - A mu. K > A mu: past the target; K < A mu: short of it.
Vec2 ismcRestingError(ModelKind kind, const Vec4& q, const Vec2& K) {
  const CraneParameters p;
  const Mat2 A = decouplingAtRest(kind, q);
  const Vec2 mu(p.coulomb_x_N, p.coulomb_theta_Nm);
  const SlidingGains g = defaultGains(ControllerType::kIsmc);
  return (K - A.diagonal().cwiseProduct(mu)).cwiseQuotient(g.lambda2);
}

class IsmcReproduction : public ::testing::TestWithParam<double> {};

TEST_P(IsmcReproduction, ReachesTheTargetWithoutSteadyStateErrorOrOvershoot) {
  const StudyRun& r = study(ControllerType::kIsmc, GetParam());
  ASSERT_TRUE(r.outcome.completed()) << r.outcome.message;
  EXPECT_LT(r.metrics.x.steady_state_error, 1e-3);
  EXPECT_LT(r.metrics.theta.steady_state_error, 0.1 * kDeg);
  EXPECT_GE(r.metrics.x.rise_time_s, 2.0);
  EXPECT_LE(r.metrics.x.rise_time_s, 3.5);
  EXPECT_GE(r.metrics.theta.rise_time_s, 2.0);
  EXPECT_LE(r.metrics.theta.rise_time_s, 3.5);
  EXPECT_LT(r.metrics.x.overshoot_percent, 1.0);
  EXPECT_LT(r.metrics.theta.overshoot_percent, 1.0);
  EXPECT_LT(r.metrics.alpha_settle_time_s, 25.0);  // swings settle (below 0.5 deg)
  EXPECT_LT(r.metrics.beta_settle_time_s, 25.0);
}

INSTANTIATE_TEST_SUITE_P(BoundaryLayers, IsmcReproduction, ::testing::Values(2.0, 0.5));

TEST(SmcReproduction, WideBoundaryLayerLeavesAClearSteadyStateError) {
  const StudyRun& r = study(ControllerType::kSmc, 2.0);
  ASSERT_TRUE(r.outcome.completed()) << r.outcome.message;
  EXPECT_GT(r.metrics.x.steady_state_error, 1e-3);
  EXPECT_GT(r.metrics.theta.steady_state_error, 1.0 * kDeg);
}

TEST(SmcReproduction, NarrowBoundaryLayerShrinksTheErrorAtHigherEffort) {
  const StudyRun& wide = study(ControllerType::kSmc, 2.0);
  const StudyRun& narrow = study(ControllerType::kSmc, 0.5);
  ASSERT_TRUE(narrow.outcome.completed()) << narrow.outcome.message;
  EXPECT_LT(narrow.metrics.x.steady_state_error, wide.metrics.x.steady_state_error);
  EXPECT_LT(narrow.metrics.theta.steady_state_error, wide.metrics.theta.steady_state_error);
  EXPECT_GT(narrow.metrics.x.peak_effort, wide.metrics.x.peak_effort);
  EXPECT_GT(narrow.metrics.theta.peak_effort, wide.metrics.theta.peak_effort);
}

TEST(Reproduction, IsmcNeedsLessPeakEffortThanSmc) {
  for (double eps : {2.0, 0.5}) {
    const StudyRun& ismc = study(ControllerType::kIsmc, eps);
    const StudyRun& smc = study(ControllerType::kSmc, eps);
    EXPECT_LT(ismc.metrics.x.peak_effort, smc.metrics.x.peak_effort) << "eps " << eps;
    EXPECT_LT(ismc.metrics.theta.peak_effort, smc.metrics.theta.peak_effort) << "eps " << eps;
  }
}

TEST(Reproduction, SwingsSettleUnderBothControllers) {
  for (ControllerType type : {ControllerType::kSmc, ControllerType::kIsmc}) {
    for (double eps : {2.0, 0.5}) {
      const StudyRun& r = study(type, eps);
      EXPECT_FALSE(std::isnan(r.metrics.alpha_settle_time_s));
      EXPECT_FALSE(std::isnan(r.metrics.beta_settle_time_s));
      EXPECT_LT(r.metrics.alpha_settle_time_s, 25.0);
      EXPECT_LT(r.metrics.beta_settle_time_s, 25.0);
    }
  }
}

// The same study with the full Lagrange model as plant and as nominal model. Lagrange's
// m13 = L m2 raises A_x from 0.118 to 0.157, so the shipped K_x = 0.0425 (tuned on the paper
// model) is below A_x mu_x = 0.0565 and the trolley ends (A_x mu_x - K_x) / lambda2 = 2.24 mm
// short; K_x = 0.06 ends (K_x - A_x mu_x) / lambda2 = 0.552 mm past the target
// (docs/reproduction.md).
StudyRun simulateLagrange(double K_x) {
  return simulate(Study{ControllerType::kIsmc, 2.0, ModelKind::kLagrange, FrictionMode::kStickSlip,
                        Vec2(K_x, NAN)});
}

TEST(Reproduction, OnTheLagrangeModelIsmcNeedsKAboveItsCoulombLevel) {
  const Vec2 K = defaultGains(ControllerType::kIsmc).K;
  const StudyRun shipped = simulateLagrange(K[0]);
  ASSERT_TRUE(shipped.outcome.completed()) << shipped.outcome.message;
  EXPECT_GT(shipped.metrics.x.steady_state_error, 1e-3);
  EXPECT_LT(shipped.metrics.x.steady_state_error, 3e-3);
  EXPECT_LT(shipped.metrics.theta.steady_state_error, 0.1 * kDeg);
  const Vec2 short_by = ismcRestingError(ModelKind::kLagrange, shipped.samples.back().x.q, K);
  EXPECT_NEAR(short_by[0], -2.24e-3, 0.01e-3);
  EXPECT_NEAR(shipped.final_error[0], short_by[0], 1e-7);
  // Never held: the trolley creeps towards that point and is still moving at 30 s.
  EXPECT_GT(shipped.samples.back().x.qd[kX], 0.0);
  EXPECT_LT(shipped.samples.back().x.qd[kX], 1e-9);
  const StudyRun raised = simulateLagrange(0.06);
  ASSERT_TRUE(raised.outcome.completed()) << raised.outcome.message;
  EXPECT_LT(raised.metrics.x.steady_state_error, 1e-3);
  EXPECT_LT(raised.metrics.theta.steady_state_error, 0.1 * kDeg);
  const Vec2 past_by =
      ismcRestingError(ModelKind::kLagrange, raised.samples.back().x.q, Vec2(0.06, K[1]));
  EXPECT_NEAR(past_by[0], 0.552e-3, 0.001e-3);
  EXPECT_NEAR(raised.final_error[0], past_by[0], 1e-7);
}

// On the paper model the shipped ISMC K sits just above A mu: the small final error is the
// offset (K - A mu) / lambda2 past the target (A at the final state: on theta it depends on
// x through m24), and K = A mu exactly ends on the target.
TEST(Reproduction, IsmcEndsAtTheOffsetOfKAboveTheCoulombLevel) {
  const StudyRun& r = study(ControllerType::kIsmc, 2.0);
  const Vec2 K = defaultGains(ControllerType::kIsmc).K;
  const Vec2 offset = ismcRestingError(ModelKind::kPaper, r.samples.back().x.q, K);
  EXPECT_NEAR(r.final_error[0], offset[0], 1e-8);
  EXPECT_NEAR(r.final_error[1], offset[1], 1e-8);
  EXPECT_NEAR(offset[0], 0.0235e-3, 0.0001e-3);
  EXPECT_NEAR(offset[1], 0.00706 * kDeg, 0.00001 * kDeg);
  EXPECT_NEAR(r.metrics.alpha_settle_time_s, 3.32, 0.005);
  EXPECT_NEAR(r.metrics.beta_settle_time_s, 3.38, 0.005);

  const CraneParameters p;
  const Vec4 target(0.3, SimulationConfig{}.setpoint[1], 0.0, 0.0);
  const Vec2 level = decouplingAtRest(ModelKind::kPaper, target)
                         .diagonal()
                         .cwiseProduct(Vec2(p.coulomb_x_N, p.coulomb_theta_Nm));
  const StudyRun at_level = simulate(
      Study{ControllerType::kIsmc, 2.0, ModelKind::kPaper, FrictionMode::kStickSlip, level});
  ASSERT_TRUE(at_level.outcome.completed()) << at_level.outcome.message;
  EXPECT_LT(std::abs(at_level.final_error[0]), 1e-8);
  EXPECT_LT(std::abs(at_level.final_error[1]), 1e-8);
}

// The paper's eq. (1) as printed (sgn(0) = 0, no static hold): SMC's trolley is not held
// inside its dead band but creeps on, so its error at 30 s differs from the stick-slip
// plant's 4.355 mm (eps = 2) and 0.003 mm (eps = 0.5).
TEST(Reproduction, SmcWithThePapersCoulombFriction) {
  const StudyRun& wide = study(ControllerType::kSmc, 2.0, FrictionMode::kCoulomb);
  ASSERT_TRUE(wide.outcome.completed()) << wide.outcome.message;
  EXPECT_NEAR(wide.final_error[0], -2.40e-3, 0.005e-3);
  EXPECT_NEAR(wide.metrics.x.steady_state_error, 2.43e-3, 0.01e-3);
  EXPECT_GT(wide.metrics.theta.steady_state_error, 1.0 * kDeg);
  const StudyRun& narrow = study(ControllerType::kSmc, 0.5, FrictionMode::kCoulomb);
  ASSERT_TRUE(narrow.outcome.completed()) << narrow.outcome.message;
  EXPECT_NEAR(narrow.final_error[0], 0.029e-3, 0.001e-3);
  EXPECT_NEAR(narrow.metrics.x.steady_state_error, 0.014e-3, 0.001e-3);

  const StudyRun& held = study(ControllerType::kSmc, 2.0);  // the stick-slip plant
  EXPECT_NEAR(held.metrics.x.steady_state_error, 4.36e-3, 0.01e-3);
  EXPECT_NEAR(study(ControllerType::kSmc, 0.5).metrics.x.steady_state_error, 0.003e-3, 0.001e-3);
}

}  // namespace
}  // namespace cranelab

namespace cranelab {
namespace {

// docs/reproduction.md: CraneLab's default ISMC (anti-windup on) parts from the paper's run
// at 1.385 s, stays within 5e-8 of it until 10 s, and at 30 s ends 0.0217 mm / 0.0109 deg
// past the target.
TEST(Reproduction, DefaultAntiWindupIsmcStaysNearThePapersLaw) {
  std::vector<Sample> paper_law, with_anti_windup;
  SimulationConfig c;
  ControllerConfig law;
  law.conditional_integration = false;
  c.controller = slidingSettings(law);
  ClosedLoopSimulation(c).run([&](const Sample& s) { paper_law.push_back(s); });
  c.controller = defaultControllerSettings(findController("ismc"));
  ClosedLoopSimulation(c).run([&](const Sample& s) { with_anti_windup.push_back(s); });
  ASSERT_EQ(paper_law.size(), with_anti_windup.size());
  // The integral is held only while s is outside the layer (during the first second of the
  // move); the runs part there, and stay within a micrometre and a microradian until 10 s.
  std::size_t first = paper_law.size();
  double worst = 0.0;
  for (std::size_t k = 0; k <= 10000; ++k) {
    if (first == paper_law.size() && paper_law[k].x.q != with_anti_windup[k].x.q) first = k;
    worst = std::max(worst, (paper_law[k].x.q - with_anti_windup[k].x.q).cwiseAbs().maxCoeff());
  }
  std::printf("first difference at step %zu; largest until 10 s %.3g\n", first, worst);
  EXPECT_GT(first, 1000u);
  EXPECT_LT(worst, 5e-8);
  const Vec2 e = actuated(with_anti_windup.back().x.q) - c.setpoint;
  EXPECT_NEAR(e[0] * 1e3, 0.0217, 0.0005);
  EXPECT_NEAR(e[1] * 180.0 / M_PI, 0.0109, 0.0005);
}

}  // namespace
}  // namespace cranelab

namespace cranelab {
namespace {

// The matrix `cranelab report` and this file share: eight runs, stable ids, and the
// command lines docs/reproduction.md gives for them.
TEST(PaperStudy, IsEightRunsWithStableIdsAndTheirCommands) {
  const std::vector<StudyScenario> all = paperStudyScenarios();
  ASSERT_EQ(all.size(), 8u);
  std::set<std::string> ids;
  for (const StudyScenario& s : all) ids.insert(s.id);
  EXPECT_EQ(ids.size(), 8u);
  const StudyScenario& ismc = studyScenario(ControllerType::kIsmc, 0.5, FrictionMode::kCoulomb);
  EXPECT_EQ(ismc.id, "ismc-eps0.5-coulomb");
  EXPECT_EQ(ismc.title, "ISMC, ε = 0.5, coulomb (eq. 1)");
  EXPECT_EQ(studyCommand(ismc),
            "cranelab simulate --controller ismc --set anti_windup=false --epsilon 0.5 "
            "--friction coulomb --out ismc-eps0.5-coulomb.csv --metrics ismc-eps0.5-coulomb.json");
  const StudyScenario& smc = studyScenario(ControllerType::kSmc, 2.0, FrictionMode::kStickSlip);
  EXPECT_EQ(studyCommand(smc),
            "cranelab simulate --controller smc --epsilon 2 --friction stick-slip "
            "--out smc-eps2-stick-slip.csv --metrics smc-eps2-stick-slip.json");
  EXPECT_FALSE(slidingConfigOf(studyConfig(ismc).controller)->conditional_integration);
}

const ClaimVerdict& claim(const std::vector<ClaimVerdict>& claims, const std::string& id) {
  for (const ClaimVerdict& c : claims)
    if (c.id == id) return c;
  throw std::out_of_range(id);
}

// On the study as it runs: every claim the tests above assert holds, and the one the paper
// makes that one gain set per controller cannot meet (both rise times about 2.5 s) does not.
TEST(PaperClaims, EveryAssertedClaimHoldsOnTheStudy) {
  const std::vector<ClaimVerdict> claims = evaluatePaperClaims(studyRuns());
  ASSERT_EQ(claims.size(), 8u);
  for (const ClaimVerdict& c : claims) {
    EXPECT_EQ(c.holds, c.asserted) << c.id << ": " << c.measured;
    EXPECT_FALSE(c.measured.empty()) << c.id;
    EXPECT_EQ(c.measured.find("stopped"), std::string::npos) << c.id;
  }
  EXPECT_FALSE(claim(claims, "rise-time-both-controllers").asserted);
  EXPECT_TRUE(assertedClaimsHold(claims));
  EXPECT_EQ(claim(claims, "smc-wide-layer-error").measured,
            "coulomb (eq. 1): 2.43 mm, 2.17°; stick-slip: 4.35 mm, 2.18°");
}

/// The study's runs without their samples (the claims read only metrics and outcomes).
std::vector<StudyRun> metricsOnly() {
  std::vector<StudyRun> runs;
  for (const StudyRun& r : studyRuns()) {
    runs.push_back({r.scenario, r.outcome, {}, r.metrics, r.final_error});
  }
  return runs;
}

StudyRun& runOf(std::vector<StudyRun>& runs, ControllerType type, double eps, FrictionMode f) {
  for (StudyRun& r : runs)
    if (r.scenario.id == studyScenario(type, eps, f).id) return r;
  throw std::out_of_range("run");
}

// The verdicts are computed from the measured values: a value moved across its threshold
// turns exactly the claims that depend on it.
TEST(PaperClaims, VerdictsFollowTheMeasuredValues) {
  std::vector<StudyRun> runs = metricsOnly();
  runOf(runs, ControllerType::kIsmc, 0.5, FrictionMode::kCoulomb).metrics.x.steady_state_error =
      1.5e-3;
  runOf(runs, ControllerType::kSmc, 0.5, FrictionMode::kStickSlip).metrics.theta.peak_effort =
      20.0;  // below the wide layer's 28.8 N m, and below ISMC's 22.3 N m
  std::vector<ClaimVerdict> claims = evaluatePaperClaims(runs);
  EXPECT_FALSE(claim(claims, "ismc-no-steady-state-error").holds);
  EXPECT_NE(claim(claims, "ismc-no-steady-state-error").measured.find("1.50 mm"),
            std::string::npos);
  EXPECT_FALSE(claim(claims, "smc-narrow-layer-trade-off").holds);
  EXPECT_FALSE(claim(claims, "ismc-less-effort").holds);
  for (const char* id :
       {"ismc-no-overshoot", "ismc-rise-time", "smc-wide-layer-error", "swings-settle"})
    EXPECT_TRUE(claim(claims, id).holds) << id;
  EXPECT_FALSE(assertedClaimsHold(claims));

  runs = metricsOnly();
  runOf(runs, ControllerType::kSmc, 2.0, FrictionMode::kCoulomb).metrics.beta_settle_time_s = NAN;
  for (StudyRun& r : runs)  // every SMC rise time into 2-3.5 s
    if (r.scenario.type == ControllerType::kSmc)
      r.metrics.x.rise_time_s = r.metrics.theta.rise_time_s = 3.0;
  claims = evaluatePaperClaims(runs);
  EXPECT_FALSE(claim(claims, "swings-settle").holds);
  EXPECT_TRUE(claim(claims, "rise-time-both-controllers").holds);
}

// A run that stopped early decides its claims as not holding, and is named.
TEST(PaperClaims, ARunThatStoppedEarlyFailsItsClaims) {
  std::vector<StudyRun> runs = metricsOnly();
  SimulationOutcome& o = runOf(runs, ControllerType::kSmc, 2.0, FrictionMode::kCoulomb).outcome;
  o.reason = StopReason::kSwingLimit;
  o.message = "swing beyond 80 deg";
  const std::vector<ClaimVerdict> claims = evaluatePaperClaims(runs);
  EXPECT_FALSE(claim(claims, "smc-wide-layer-error").holds);
  EXPECT_NE(claim(claims, "smc-wide-layer-error").measured.find("stopped early: smc-eps2-coulomb"),
            std::string::npos);
  EXPECT_TRUE(claim(claims, "ismc-no-steady-state-error").holds);
}

}  // namespace
}  // namespace cranelab

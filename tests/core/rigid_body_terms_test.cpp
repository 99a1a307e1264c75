// The fast evaluation of the dynamics gives the same bits as the evaluation it replaced, so
// that `cranelab simulate` writes the same files (issue 10, section 5): PlantModel::terms()
// (one sin/cos per swing angle for M, C and G) and solvePartialPivLu4() (Eigen's 4x4 LU
// without its bookkeeping). Compared bit for bit, so 0 and -0 differ and NaN equals NaN.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/LU>

#include "control/reduced_dynamics.h"
#include "dynamics/forward_dynamics.h"
#include "dynamics/friction.h"
#include "dynamics/lagrange_model.h"
#include "dynamics/lu4.h"
#include "dynamics/paper_model.h"
#include "dynamics/stiction.h"

extern "C" void sincos(double, double*, double*);  // glibc; GCC emits it for sin/cos pairs

namespace cranelab {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::uint64_t bits(double v) {
  return std::bit_cast<std::uint64_t>(v);
}

template <typename A, typename B>
::testing::AssertionResult sameBits(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      if (bits(a(i, j)) != bits(b(i, j)))
        return ::testing::AssertionFailure()
               << "(" << i << ", " << j << "): " << a(i, j) << " vs " << b(i, j);
  return ::testing::AssertionSuccess();
}

// --- The evaluation as it was before the change (commit cf06d63), kept verbatim. ---
namespace before {

Vec4 gravity(const CraneParameters& p, const Vec4& q) {
  const double mgl = p.payload_mass_kg * p.gravity_m_per_s2 * p.cable_length_m;
  Vec4 g = Vec4::Zero();
  g[kAlpha] = mgl * std::cos(q[kBeta]) * std::sin(q[kAlpha]);
  g[kBeta] = mgl * std::cos(q[kAlpha]) * std::sin(q[kBeta]);
  return g;
}

Mat4 paperMassMatrix(const CraneParameters& p, const Vec4& q) {
  const double m1 = p.trolley_mass_kg, m2 = p.payload_mass_kg, L = p.cable_length_m;
  const double x = q[kX], ca = std::cos(q[kAlpha]), cb = std::cos(q[kBeta]);
  Mat4 M = Mat4::Zero();
  M(0, 0) = m1 + m2;
  M(1, 1) = p.jib_inertia_kgm2 + 0.75 * L * L * m2 + (m1 + m2) * x * x -
            0.25 * L * L * m2 * std::cos(2.0 * q[kAlpha]) -
            0.5 * L * L * m2 * ca * ca * std::cos(2.0 * q[kBeta]);
  M(1, 3) = L * m2 * x * ca * cb;
  M(2, 0) = L * m2 * ca;
  M(2, 2) = p.payload_inertia_kgm2 + L * L * m2;
  M(3, 1) = L * m2 * x * ca * cb;
  M(3, 3) = p.payload_inertia_kgm2 + L * L * m2 * ca * ca;
  return M;
}

Vec4 paperCoriolis(const CraneParameters& p, const Vec4& q, const Vec4& qd) {
  const double m1 = p.trolley_mass_kg, m2 = p.payload_mass_kg, L = p.cable_length_m;
  const double x = q[kX], ca = std::cos(q[kAlpha]), cb = std::cos(q[kBeta]);
  const double xd = qd[kX], thd = qd[kTheta], ad = qd[kAlpha], bd = qd[kBeta];
  Vec4 c;
  c[0] = 0.0;
  c[1] = 2.0 * (m1 + m2) * x * xd * thd + 2.0 * L * m2 * x * thd * ad * ca;
  c[2] = -L * m2 * x * thd * thd * ca - 2.0 * L * L * m2 * thd * bd * ca * ca * cb;
  c[3] = 2.0 * L * m2 * xd * thd * ca * cb + 2.0 * L * L * m2 * thd * ad * ca * ca * cb;
  return c;
}

Mat4 symmetricFromUpper(Mat4 m) {
  m.triangularView<Eigen::StrictlyLower>() = m.transpose().triangularView<Eigen::StrictlyLower>();
  return m;
}

Mat4 lagrangeMassMatrix(const CraneParameters& p, const Vec4& q) {
  const double m1 = p.trolley_mass_kg, m2 = p.payload_mass_kg, L = p.cable_length_m;
  const double x = q[kX], sa = std::sin(q[kAlpha]), ca = std::cos(q[kAlpha]);
  const double sb = std::sin(q[kBeta]), cb = std::cos(q[kBeta]);
  const double reach = x + L * sa;
  Mat4 M = Mat4::Zero();
  M(0, 0) = m1 + m2;
  M(0, 1) = -m2 * L * ca * sb;
  M(0, 2) = m2 * L * ca;
  M(1, 1) = p.jib_inertia_kgm2 + m1 * x * x + m2 * (reach * reach + L * L * ca * ca * sb * sb);
  M(1, 2) = -m2 * L * sb * (L + x * sa);
  M(1, 3) = m2 * L * ca * cb * reach;
  M(2, 2) = p.payload_inertia_kgm2 + m2 * L * L;
  M(3, 3) = p.payload_inertia_kgm2 + m2 * L * L * ca * ca;
  return symmetricFromUpper(M);
}

std::array<Mat4, 4> lagrangePartials(const CraneParameters& p, const Vec4& q) {
  const double m1 = p.trolley_mass_kg, m2 = p.payload_mass_kg, L = p.cable_length_m;
  const double x = q[kX], sa = std::sin(q[kAlpha]), ca = std::cos(q[kAlpha]);
  const double sb = std::sin(q[kBeta]), cb = std::cos(q[kBeta]);
  const double reach = x + L * sa;
  std::array<Mat4, 4> d;
  for (Mat4& m : d) m.setZero();
  Mat4& dx = d[kX];
  dx(1, 1) = 2.0 * m1 * x + 2.0 * m2 * reach;
  dx(1, 2) = -m2 * L * sb * sa;
  dx(1, 3) = m2 * L * ca * cb;
  Mat4& da = d[kAlpha];
  da(0, 1) = m2 * L * sa * sb;
  da(0, 2) = -m2 * L * sa;
  da(1, 1) = m2 * (2.0 * reach * L * ca - 2.0 * L * L * ca * sa * sb * sb);
  da(1, 2) = -m2 * L * sb * x * ca;
  da(1, 3) = m2 * L * cb * (L * (ca * ca - sa * sa) - x * sa);
  da(3, 3) = -2.0 * m2 * L * L * ca * sa;
  Mat4& db = d[kBeta];
  db(0, 1) = -m2 * L * ca * cb;
  db(1, 1) = 2.0 * m2 * L * L * ca * ca * sb * cb;
  db(1, 2) = -m2 * L * cb * (L + x * sa);
  db(1, 3) = -m2 * L * ca * sb * reach;
  for (Mat4& m : d) m = symmetricFromUpper(m);
  return d;
}

Vec4 lagrangeCoriolis(const CraneParameters& p, const Vec4& q, const Vec4& qd) {
  const std::array<Mat4, 4> dM = lagrangePartials(p, q);
  Mat4 mdot = Mat4::Zero();
  Vec4 half_gradient;
  for (int i = 0; i < 4; ++i) {
    mdot += dM[i] * qd[i];
    half_gradient[i] = 0.5 * qd.dot(dM[i] * qd);
  }
  return mdot * qd - half_gradient;
}

Mat4 massMatrix(const PlantModel& m, const Vec4& q) {
  return m.kind() == ModelKind::kPaper ? paperMassMatrix(m.parameters(), q)
                                       : lagrangeMassMatrix(m.parameters(), q);
}

Vec4 coriolis(const PlantModel& m, const Vec4& q, const Vec4& qd) {
  return m.kind() == ModelKind::kPaper ? paperCoriolis(m.parameters(), q, qd)
                                       : lagrangeCoriolis(m.parameters(), q, qd);
}

/// forwardDynamics with friction as it was: Eigen's LU.
Vec4 forwardDynamics(const PlantModel& m, const Vec4& q, const Vec4& qd, const Vec2& u) {
  Vec4 rhs = -coriolis(m, q, qd) - gravity(m.parameters(), q);
  rhs.head<2>() += u;
  rhs -= frictionForces(m.parameters(), qd);
  return massMatrix(m, q).partialPivLu().solve(rhs);
}

/// heldForwardDynamics as it was: Eigen's LU on the constrained M.
HeldDynamics heldForwardDynamics(const PlantModel& m, const Vec4& q, const Vec4& qd, const Vec2& u,
                                 const StuckAxes& stuck) {
  Vec4 rhs = -coriolis(m, q, qd) - gravity(m.parameters(), q);
  rhs.head<2>() += u;
  rhs -= frictionForces(m.parameters(), qd);
  const Mat4 M = massMatrix(m, q);
  Mat4 constrained = M;
  Vec4 constrained_rhs = rhs;
  for (int i = 0; i < 2; ++i) {
    if (!stuck.held[i]) continue;
    constrained.row(i).setZero();
    constrained(i, i) = 1.0;
    constrained_rhs[i] = 0.0;
  }
  HeldDynamics out;
  out.qdd = constrained.partialPivLu().solve(constrained_rhs);
  const Vec4 unbalanced = rhs - M * out.qdd;
  for (int i = 0; i < 2; ++i) out.holding_force[i] = stuck.held[i] ? unbalanced[i] : 0.0;
  return out;
}

}  // namespace before

/// States across and beyond the simulation's range (swing up to the 80 deg limit and past
/// it, velocities of either sign, exact zeros).
CraneState randomState(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pos(-0.2, 1.2), ang(-100 * kDeg, 100 * kDeg),
      th(-2 * M_PI, 2 * M_PI), vel(-3.0, 3.0);
  std::bernoulli_distribution zero(0.05);
  auto maybeZero = [&](double v) { return zero(rng) ? 0.0 : v; };
  CraneState s;
  s.q << maybeZero(pos(rng)), maybeZero(th(rng)), maybeZero(ang(rng)), maybeZero(ang(rng));
  s.qd << maybeZero(vel(rng)), maybeZero(vel(rng)), maybeZero(vel(rng)), maybeZero(vel(rng));
  return s;
}

class RigidBodyTermsTest : public ::testing::TestWithParam<ModelKind> {};

TEST_P(RigidBodyTermsTest, EqualTheEvaluationBeforeTheChangeBitForBit) {
  const auto model = makePlantModel(GetParam(), CraneParameters{});
  std::mt19937_64 rng(10);
  for (int i = 0; i < 200000; ++i) {
    const CraneState s = randomState(rng);
    const RigidBodyTerms t = model->terms(s.q, s.qd);
    ASSERT_TRUE(sameBits(t.M, before::massMatrix(*model, s.q))) << "M, state " << i;
    ASSERT_TRUE(sameBits(t.C, before::coriolis(*model, s.q, s.qd))) << "C, state " << i;
    ASSERT_TRUE(sameBits(t.G, before::gravity(model->parameters(), s.q))) << "G, state " << i;
  }
}

TEST_P(RigidBodyTermsTest, EqualThePerFunctionEvaluationBitForBit) {
  const auto model = makePlantModel(GetParam(), CraneParameters{});
  std::mt19937_64 rng(11);
  for (int i = 0; i < 100000; ++i) {
    const CraneState s = randomState(rng);
    const RigidBodyTerms t = model->terms(s.q, s.qd);
    ASSERT_TRUE(sameBits(t.M, model->massMatrix(s.q))) << "state " << i;
    ASSERT_TRUE(sameBits(t.C, model->coriolis(s.q, s.qd))) << "state " << i;
    ASSERT_TRUE(sameBits(t.G, model->gravity(s.q))) << "state " << i;
  }
}

TEST_P(RigidBodyTermsTest, ForwardDynamicsEqualsTheEvaluationBeforeTheChangeBitForBit) {
  const auto model = makePlantModel(GetParam(), CraneParameters{});
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> force(-30.0, 30.0);
  for (int i = 0; i < 200000; ++i) {
    const CraneState s = randomState(rng);
    const Vec2 u(force(rng), force(rng));
    ASSERT_TRUE(sameBits(forwardDynamics(*model, s.q, s.qd, u, true),
                         before::forwardDynamics(*model, s.q, s.qd, u)))
        << "state " << i;
  }
}

TEST_P(RigidBodyTermsTest, HeldForwardDynamicsEqualsTheEvaluationBeforeTheChangeBitForBit) {
  const auto model = makePlantModel(GetParam(), CraneParameters{});
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> force(-30.0, 30.0);
  for (int i = 0; i < 100000; ++i) {
    CraneState s = randomState(rng);
    const StuckAxes stuck{{i % 4 == 1 || i % 4 == 3, i % 4 >= 2}};
    for (int a = 0; a < 2; ++a)
      if (stuck.held[a]) s.qd[a] = 0.0;  // a held axis is at rest
    const Vec2 u(force(rng), force(rng));
    const HeldDynamics now = heldForwardDynamics(*model, s.q, s.qd, u, stuck);
    const HeldDynamics then = before::heldForwardDynamics(*model, s.q, s.qd, u, stuck);
    ASSERT_TRUE(sameBits(now.qdd, then.qdd)) << "state " << i;
    ASSERT_TRUE(sameBits(now.holding_force, then.holding_force)) << "state " << i;
  }
}

TEST_P(RigidBodyTermsTest, SwingRowsAreTheSwingRowsOfTermsBitForBit) {
  const auto model = makePlantModel(GetParam(), CraneParameters{});
  std::mt19937_64 rng(17);
  for (int i = 0; i < 100000; ++i) {
    const CraneState s = randomState(rng);
    const SwingRows r = model->swingRows(s.q, s.qd);
    const RigidBodyTerms t = model->terms(s.q, s.qd);
    ASSERT_TRUE(sameBits(r.M, t.M.bottomRows<2>())) << "M, state " << i;
    ASSERT_TRUE(sameBits(r.C, t.C.tail<2>())) << "C, state " << i;
    ASSERT_TRUE(sameBits(r.G, t.G.tail<2>())) << "G, state " << i;
  }
}

// A crane standing still: both axes held, q'' from the swing rows alone (the held step's
// stages) equals the constrained solve of the whole system, and the input does not enter.
TEST_P(RigidBodyTermsTest, BothHeldAccelerationEqualsTheConstrainedSolveBitForBit) {
  const auto model = makePlantModel(GetParam(), CraneParameters{});
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> force(-30.0, 30.0);
  const StuckAxes both{{true, true}};
  for (int i = 0; i < 100000; ++i) {
    CraneState s = randomState(rng);
    s.qd[kX] = s.qd[kTheta] = 0.0;
    const Vec2 u(force(rng), force(rng));
    ASSERT_TRUE(sameBits(bothHeldAcceleration(*model, s.q, s.qd),
                         before::heldForwardDynamics(*model, s.q, s.qd, u, both).qdd))
        << "state " << i;
  }
}

// The stick-slip check of a crane at rest (both axes held): bothHeldCheck's q'' and holding
// force magnitudes are heldForwardDynamics' bit for bit, for inputs of either sign, zeros of
// either sign, non-finite inputs, swing angles too small for libm's sin and cos, and x = 0.
TEST_P(RigidBodyTermsTest, BothHeldCheckEqualsHeldForwardDynamicsBitForBit) {
  const auto model = makePlantModel(GetParam(), CraneParameters{});
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> force(-30.0, 30.0), small(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 9);
  const double special[] = {0.0, -0.0, std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::quiet_NaN()};
  const StuckAxes both{{true, true}};
  for (int i = 0; i < 200000; ++i) {
    CraneState s = randomState(rng);
    s.qd[kX] = s.qd[kTheta] = 0.0;
    if (i % 3 == 0) s.q[kAlpha] *= 1e-9;  // below 2^-27: no libm call
    if (i % 5 == 0) s.q[kBeta] *= 1e-12;
    Vec2 u(i % 2 ? small(rng) : force(rng), i % 2 ? small(rng) : force(rng));
    for (double& v : u)
      if (const int k = pick(rng); k < static_cast<int>(std::size(special))) v = special[k];
    const BothHeldCheck fast = bothHeldCheck(*model, s.q, s.qd, u);
    const HeldDynamics full = heldForwardDynamics(*model, s.q, s.qd, u, both);
    ASSERT_TRUE(sameBits(fast.qdd, full.qdd)) << "state " << i;
    ASSERT_TRUE(sameBits(fast.holding_magnitude, full.holding_force.cwiseAbs()))
        << "state " << i << ", u " << u.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(BothModels, RigidBodyTermsTest,
                         ::testing::Values(ModelKind::kPaper, ModelKind::kLagrange),
                         [](const auto& info) { return std::string(modelKindName(info.param)); });

// terms() shares one sin/cos pair per angle, which GCC compiles to glibc's sincos; the
// evaluation before called sin and cos separately in places. They agree on every input
// tried (45 M, including random bit patterns, while this was written).
TEST(SwingTrig, GlibcSincosEqualsSinAndCos) {
  double (*volatile separate_sin)(double) = std::sin;  // volatile: GCC may not fuse these
  double (*volatile separate_cos)(double) = std::cos;
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> swing(-2.0, 2.0), wide(-1e6, 1e6);
  std::uniform_int_distribution<std::uint64_t> pattern;
  for (int i = 0; i < 1000000; ++i) {
    const double x = i % 4 == 0   ? wide(rng)
                     : i % 4 == 1 ? std::bit_cast<double>(pattern(rng))
                     : i % 4 == 2 ? 2.0 * swing(rng)
                                  : swing(rng);
    double s = 0.0, c = 0.0;
    sincos(x, &s, &c);
    ASSERT_EQ(bits(s), bits(separate_sin(x))) << x;
    ASSERT_EQ(bits(c), bits(separate_cos(x))) << x;
  }
}

// swingTrig and doubleAngleCos remember their last angles (one state is evaluated several
// times in a step); the memo must key on the bits: +0 and -0 compare equal but their sines
// differ, and a NaN must give NaN, not the previous values.
TEST(SwingTrig, TheMemoKeysOnTheAnglesBitsAndEqualsLibm) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double angles[] = {0.3, 0.3, 0.0, -0.0, 0.0, nan, 0.3, nan, -1.2, -1.2, 1e-300, -0.0};
  for (int i = 0; i + 1 < static_cast<int>(std::size(angles)); ++i) {
    const Vec4 q(0.1, 0.2, angles[i], angles[i + 1]);
    const SwingTrig t = swingTrig(q);
    const DoubleAngleCos c2 = doubleAngleCos(q);
    EXPECT_EQ(bits(t.sa), bits(std::sin(q[kAlpha]))) << i;
    EXPECT_EQ(bits(t.ca), bits(std::cos(q[kAlpha]))) << i;
    EXPECT_EQ(bits(t.sb), bits(std::sin(q[kBeta]))) << i;
    EXPECT_EQ(bits(t.cb), bits(std::cos(q[kBeta]))) << i;
    EXPECT_EQ(bits(c2.c2a), bits(std::cos(2.0 * q[kAlpha]))) << i;
    EXPECT_EQ(bits(c2.c2b), bits(std::cos(2.0 * q[kBeta]))) << i;
  }
}

// Below 2^-27 swingTrig and doubleAngleCos do not call libm (sin x = x, cos x = 1): the same
// bits as libm's on both sides of the threshold, subnormals and zeros of either sign
// included. Through volatile pointers, so that GCC cannot fold or fuse the calls.
TEST(SwingTrig, TinyAnglesGiveLibmsBits) {
  double (*volatile libm_sin)(double) = std::sin;
  double (*volatile libm_cos)(double) = std::cos;
  std::vector<double> angles = {0.0, -0.0, 4.9e-324, 1e-300, 1e-9, 7.45e-9, 1e-8};
  for (double t : {0x1p-27, 0x1p-28}) {  // the thresholds of the angle and of 2 x angle
    double below = t, above = t;
    for (int k = 0; k < 1000; ++k) {
      angles.push_back(below = std::nextafter(below, 0.0));
      angles.push_back(above = std::nextafter(above, 1.0));
    }
  }
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> exponent(-1074.0, -20.0);
  for (int k = 0; k < 200000; ++k) angles.push_back(std::exp2(exponent(rng)));
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double a = i % 2 ? -angles[i] : angles[i];
    const double b = angles[angles.size() - 1 - i];
    const Vec4 q(0.1, 0.2, a, b);
    const SwingTrig t = swingTrig(q);
    const DoubleAngleCos c2 = doubleAngleCos(q);
    ASSERT_EQ(bits(t.sa), bits(libm_sin(a))) << a;
    ASSERT_EQ(bits(t.ca), bits(libm_cos(a))) << a;
    ASSERT_EQ(bits(t.sb), bits(libm_sin(b))) << b;
    ASSERT_EQ(bits(t.cb), bits(libm_cos(b))) << b;
    ASSERT_EQ(bits(c2.c2a), bits(libm_cos(2.0 * a))) << a;
    ASSERT_EQ(bits(c2.c2b), bits(libm_cos(2.0 * b))) << b;
  }
}

/// A random matrix of one of the shapes the LU must agree on: dense, the models' sparsity
/// with random values, random zeros, repeated values (pivot ties), a zero column, and
/// entries that are infinite or NaN.
Mat4 randomMatrix(std::mt19937_64& rng, int shape) {
  std::uniform_real_distribution<double> value(-10.0, 10.0);
  std::uniform_int_distribution<int> pick(0, 3);
  Mat4 m;
  for (int i = 0; i < 16; ++i) m.data()[i] = value(rng);
  switch (shape) {
    case 0:  // dense
      break;
    case 1:  // the paper's M: m00, m11, m13, m20, m22, m31 and m33 only (its fast path),
             // sometimes with m13 = m31 = +-0 (x = 0) or a pivot smaller than m20 or m31
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          if (!((i == j) || (i == 1 && j == 3) || (i == 3 && j == 1) || (i == 2 && j == 0)))
            m(i, j) = 0.0;
      if (pick(rng) == 0) m(1, 3) = m(3, 1) = pick(rng) % 2 ? 0.0 : -0.0;
      if (pick(rng) > 1) m(0, 0) = std::abs(m(0, 0));
      break;
    case 2:  // random zeros, some negative
      for (int k = 0; k < 8; ++k) m(pick(rng), pick(rng)) = k % 2 ? 0.0 : -0.0;
      break;
    case 3:  // ties: a few values repeated, with either sign
      for (int k = 0; k < 16; ++k) m.data()[k] = (k % 3 ? 1.0 : -1.0) * (1 + pick(rng));
      break;
    case 4:  // a zero column: singular
      m.col(pick(rng)).setZero();
      break;
    default:  // a non-finite entry
      m(pick(rng), pick(rng)) = shape == 5 ? std::numeric_limits<double>::infinity()
                                           : std::numeric_limits<double>::quiet_NaN();
      break;
  }
  return m;
}

TEST(SolvePartialPivLu4, EqualsEigensPartialPivLuBitForBit) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> value(-10.0, 10.0);
  std::uniform_int_distribution<int> entry(0, 7);
  for (int i = 0; i < 700000; ++i) {
    const Mat4 a = randomMatrix(rng, i % 7);
    Vec4 b;
    for (double& v : b) v = value(rng);
    if (i % 3 == 0) {  // zeros of either sign in b: the paper path's exact branches
      const int e = entry(rng);
      if (e < 4) b[e] = e % 2 ? 0.0 : -0.0;
    }
    ASSERT_TRUE(sameBits(solvePartialPivLu4(a, b), Mat4(a).partialPivLu().solve(b)))
        << "shape " << i % 7 << ", matrix\n"
        << a << "\nb " << b.transpose();
  }
}

TEST(SolvePartialPivLu4, EqualsEigensPartialPivLuOnTheModelsMassMatrices) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> value(-30.0, 30.0);
  for (ModelKind kind : {ModelKind::kPaper, ModelKind::kLagrange}) {
    const auto model = makePlantModel(kind, CraneParameters{});
    for (int i = 0; i < 100000; ++i) {
      const Mat4 m = model->massMatrix(randomState(rng).q);
      const Vec4 b(value(rng), value(rng), value(rng), value(rng));
      ASSERT_TRUE(sameBits(solvePartialPivLu4(m, b), m.partialPivLu().solve(b)));
    }
  }
}

// Both actuated axes held: the solve with the unit rows folded equals Eigen's on the whole
// system, for the swing rows of every matrix shape above (the paper's pattern and not,
// ties, zeros, non-finite entries) and zeros of either sign on the right.
TEST(SolvePartialPivLu4, WithTheActuatedRowsHeldEqualsEigensOnTheWholeSystem) {
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> value(-10.0, 10.0);
  std::uniform_int_distribution<int> entry(0, 3);
  for (int i = 0; i < 700000; ++i) {
    const Eigen::Matrix<double, 2, 4> swing = randomMatrix(rng, i % 7).bottomRows<2>();
    Vec2 rhs(value(rng), value(rng));
    if (i % 3 == 0) {
      const int e = entry(rng);
      if (e < 2) rhs[e] = e % 2 ? 0.0 : -0.0;
    }
    Mat4 a = Mat4::Zero();
    a(0, 0) = a(1, 1) = 1.0;
    a.bottomRows<2>() = swing;
    const Vec4 b(0.0, 0.0, rhs[0], rhs[1]);
    ASSERT_TRUE(sameBits(solveWithActuatedRowsHeld(swing, rhs), a.partialPivLu().solve(b)))
        << "shape " << i % 7 << ", matrix\n"
        << a << "\nb " << b.transpose();
  }
}

// The same on the paper model's held system at its own magnitudes (|m20|, |m31| <= 1: the
// inline path of solveWithActuatedRowsHeld), with zeros of either sign and non-finite values.
TEST(SolvePartialPivLu4, WithTheActuatedRowsHeldOnThePaperPatternEqualsEigens) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), value(-10.0, 10.0);
  std::uniform_int_distribution<int> pick(0, 11);
  const double special[] = {0.0,
                            -0.0,
                            std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::quiet_NaN(),
                            1e-300,
                            1e300};
  auto maybe = [&](double v) {
    const int k = pick(rng);
    return k < static_cast<int>(std::size(special)) && k % 2 ? special[k] : v;
  };
  for (int i = 0; i < 700000; ++i) {
    Eigen::Matrix<double, 2, 4> swing;
    swing << maybe(unit(rng)), 0.0, maybe(value(rng)), 0.0,  //
        0.0, maybe(unit(rng)), 0.0, maybe(value(rng));
    const Vec2 rhs(maybe(value(rng)), maybe(value(rng)));
    Mat4 a = Mat4::Zero();
    a(0, 0) = a(1, 1) = 1.0;
    a.bottomRows<2>() = swing;
    const Vec4 b(0.0, 0.0, rhs[0], rhs[1]);
    ASSERT_TRUE(sameBits(solveWithActuatedRowsHeld(swing, rhs), a.partialPivLu().solve(b)))
        << "matrix\n"
        << a << "\nb " << b.transpose();
  }
}

// isInvertible finds the largest |entry| without Eigen's visitor; its answer must be that
// of the formula it replaced on every matrix, NaN and infinite entries included.
TEST(IsInvertible, AnswersAsTheEigenFormulaItReplaced) {
  const auto before = [](const Mat2& m) {
    const double scale = m.cwiseAbs().maxCoeff();
    return std::isfinite(scale) && scale > 0.0 && std::abs(m.determinant()) > 1e-12 * scale * scale;
  };
  std::mt19937_64 rng(20);
  std::uniform_real_distribution<double> value(-10.0, 10.0);
  std::uniform_int_distribution<int> kind(0, 9);
  const double special[] = {0.0,
                            -0.0,
                            std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::quiet_NaN(),
                            1e-300,
                            1e300};
  int singular = 0;
  for (int i = 0; i < 500000; ++i) {
    Mat2 m;
    for (double& v : m.reshaped()) {
      const int k = kind(rng);
      v = k < static_cast<int>(std::size(special)) && i % 2 ? special[k] : value(rng);
    }
    if (i % 5 == 0) m.row(1) = 2.0 * m.row(0);  // singular
    singular += before(m) ? 0 : 1;
    ASSERT_EQ(isInvertible(m), before(m)) << m;
  }
  EXPECT_GT(singular, 100000);  // both answers were exercised
}

}  // namespace
}  // namespace cranelab

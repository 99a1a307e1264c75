#include "dynamics/paper_model.h"

#include <cmath>

namespace cranelab {
namespace {

/// The entries of M's swing rows (alpha, beta); the others there are 0 as printed.
struct SwingMass {
  double m20, m22, m31, m33;
};

SwingMass swingMass(const CraneParameters& p, double x, const SwingTrig& t) {
  const double m2 = p.payload_mass_kg, L = p.cable_length_m, ca = t.ca, cb = t.cb;
  return {L * m2 * ca,                          // m31 (m13 is printed as 0)
          p.payload_inertia_kgm2 + L * L * m2,  //
          L * m2 * x * ca * cb,                 // m42
          p.payload_inertia_kgm2 + L * L * m2 * ca * ca};
}

/// Entries alpha and beta of C: written once, for coriolis() and swingRows() alike, so that
/// the two give the same bits.
Vec2 swingCoriolis(const CraneParameters& p, const Vec4& q, const Vec4& qd, const SwingTrig& t) {
  const double m2 = p.payload_mass_kg, L = p.cable_length_m;
  const double x = q[kX], ca = t.ca, cb = t.cb;
  const double xd = qd[kX], thd = qd[kTheta], ad = qd[kAlpha], bd = qd[kBeta];
  return {-L * m2 * x * thd * thd * ca - 2.0 * L * L * m2 * thd * bd * ca * ca * cb,
          2.0 * L * m2 * xd * thd * ca * cb + 2.0 * L * L * m2 * thd * ad * ca * ca * cb};
}

}  // namespace

RigidBodyTerms PaperModel::terms(const Vec4& q, const Vec4& qd) const {
  const SwingTrig t = swingTrig(q);
  return {massMatrix(q, t), coriolis(q, qd, t), gravity(t)};
}

SwingRows PaperModel::swingRows(const Vec4& q, const Vec4& qd) const {
  const SwingTrig t = swingTrig(q);
  const SwingMass s = swingMass(parameters(), q[kX], t);
  SwingRows r;
  r.M << s.m20, 0.0, s.m22, 0.0,  //
      0.0, s.m31, 0.0, s.m33;
  r.C = swingCoriolis(parameters(), q, qd, t);
  r.G = gravity(t).tail<2>();
  return r;
}

Mat4 PaperModel::massMatrix(const Vec4& q, const SwingTrig& t) const {
  const CraneParameters& p = parameters();
  const double m1 = p.trolley_mass_kg, m2 = p.payload_mass_kg, L = p.cable_length_m;
  const double x = q[kX], ca = t.ca;
  const DoubleAngleCos c2 = doubleAngleCos(q);
  const double m11 = p.jib_inertia_kgm2 + 0.75 * L * L * m2 + (m1 + m2) * x * x -
                     0.25 * L * L * m2 * c2.c2a - 0.5 * L * L * m2 * ca * ca * c2.c2b;
  const SwingMass s = swingMass(p, x, t);
  // m24 as printed, the same expression as m42: one value, which stiction.cpp's check of a
  // crane at rest takes from the swing rows.
  const double m13 = s.m31;
  // Every entry written once: Mat4::Zero() and then the entries made GCC zero the matrix
  // with `rep stos`, whose start-up was most of this function's time. The zeros are +0 as
  // before (lu4.cpp's fast path relies on them).
  Mat4 M;
  M << m1 + m2, 0.0, 0.0, 0.0,  //
      0.0, m11, 0.0, m13,       //
      s.m20, 0.0, s.m22, 0.0,   //
      0.0, s.m31, 0.0, s.m33;
  return M;
}

Vec4 PaperModel::coriolis(const Vec4& q, const Vec4& qd, const SwingTrig& t) const {
  const CraneParameters& p = parameters();
  const double m1 = p.trolley_mass_kg, m2 = p.payload_mass_kg, L = p.cable_length_m;
  const double x = q[kX], ca = t.ca;
  const double xd = qd[kX], thd = qd[kTheta], ad = qd[kAlpha];
  const Vec2 swing = swingCoriolis(p, q, qd, t);
  Vec4 c;
  c[0] = 0.0;  // b11 holds only friction
  c[1] = 2.0 * (m1 + m2) * x * xd * thd + 2.0 * L * m2 * x * thd * ad * ca;
  c[2] = swing[0];
  c[3] = swing[1];
  return c;
}

}  // namespace cranelab

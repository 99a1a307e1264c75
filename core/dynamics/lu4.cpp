#include "dynamics/lu4.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <utility>

namespace cranelab {
namespace {

/// Row of the first largest |entry| in column k from row k down: Eigen's maxCoeff visitor
/// (a strict >, so ties and NaNs keep the earlier row).
int pivotRow(const Mat4& lu, int k, double* biggest) {
  int row = k;
  *biggest = std::abs(lu(k, k));
  for (int i = k + 1; i < 4; ++i) {
    if (std::abs(lu(i, k)) > *biggest) {
      *biggest = std::abs(lu(i, k));
      row = i;
    }
  }
  return row;
}

/// Eigen's PartialPivLU<Mat4>: factor, then the two unrolled triangular solves.
Vec4 solveDense(const Mat4& a, const Vec4& b) {
  // Factor P A = L U in place (Eigen's unblocked_lu). The rows of b follow the rows of A,
  // which is what Eigen's P * b does.
  Mat4 lu = a;
  Vec4 x = b;
  for (int k = 0; k < 3; ++k) {
    double biggest = 0.0;
    const int p = pivotRow(lu, k, &biggest);
    if (biggest != 0.0) {  // a zero column is left as it is, as Eigen does
      if (p != k) lu.row(k).swap(lu.row(p));
      for (int i = k + 1; i < 4; ++i) lu(i, k) /= lu(k, k);
    }
    std::swap(x[k], x[p]);
    for (int j = k + 1; j < 4; ++j)
      for (int i = k + 1; i < 4; ++i) lu(i, j) -= lu(i, k) * lu(k, j);
  }
  // L y = P b, L unit lower (Eigen's unrolled triangular solve: row by row, each row's
  // dot product summed as a balanced tree, p0 + (p1 + p2)).
  x[1] -= lu(1, 0) * x[0];
  x[2] -= lu(2, 0) * x[0] + lu(2, 1) * x[1];
  x[3] -= lu(3, 0) * x[0] + (lu(3, 1) * x[1] + lu(3, 2) * x[2]);
  // U x = y, from the last row up.
  x[3] /= lu(3, 3);
  x[2] -= lu(2, 3) * x[3];
  x[2] /= lu(2, 2);
  x[1] -= lu(1, 2) * x[2] + lu(1, 3) * x[3];
  x[1] /= lu(1, 1);
  x[0] -= lu(0, 1) * x[1] + (lu(0, 2) * x[2] + lu(0, 3) * x[3]);
  x[0] /= lu(0, 0);
  return x;
}

/// True when every entry outside the paper model's pattern (m00, m11, m13, m20, m22, m31,
/// m33) is +0, as PaperModel::massMatrix leaves it.
[[gnu::always_inline]] inline bool hasPaperPattern(const Mat4& a) {
  const std::uint64_t outside =
      std::bit_cast<std::uint64_t>(a(0, 1)) | std::bit_cast<std::uint64_t>(a(0, 2)) |
      std::bit_cast<std::uint64_t>(a(0, 3)) | std::bit_cast<std::uint64_t>(a(1, 0)) |
      std::bit_cast<std::uint64_t>(a(1, 2)) | std::bit_cast<std::uint64_t>(a(2, 1)) |
      std::bit_cast<std::uint64_t>(a(2, 3)) | std::bit_cast<std::uint64_t>(a(3, 0)) |
      std::bit_cast<std::uint64_t>(a(3, 2));
  return outside == 0;
}

/// solveDense for a matrix of the paper's pattern, with the same bits, or false when the
/// conditions below do not hold (then solveDense must be used).
///
/// Why the bits are the same. With finite entries, m00 > 0, m11, m22 != 0 and no row swap
/// (|m20| <= m00, |m31| <= |m11|), solveDense computes:
///  - k = 0: l10 = +0 / m00 = +0, l20 = m20 / m00, l30 = +0. Every update of rows 1..3 is
///    v - l_i0 * (+0): v - (+0) for rows 1 and 3 (v itself, -0 included), and for row 2
///    +0 - (+-0) = +0 or m22 - (+-0) = m22 (m22 != 0). The trailing 3x3 is unchanged.
///  - k = 1: l21 = +0 / m11, l31 = m31 / m11; (2,2) stays m22, (2,3) = +0 - (+-0) = +0,
///    (3,2) = +0 - (+-0) = +0, (3,3) = m33 - l31 * m13 =: u33.
///  - k = 2: l32 = +0 / m22; (3,3) = u33 - (+-0) * (+0) = u33 when u33 != 0.
/// The triangular solves below are solveDense's own operations on these values, except
/// that x2 = (y2 - (+0) x3) / m22 is taken as y2 / m22 and x0 = (y0 - (+-0 sums)) / m00
/// as y0 / m00: equal when y2 (y0) != 0 and x1, x2, x3 are finite (a product with +0 is
/// then +-0, and y - (+-0) = y for y != 0). When y2 or y0 is 0 the full expression is
/// used; non-finite results fall back to solveDense. What this saves is latency, not
/// work: the divisions no longer wait for each other (x0 and x2 for x3 and x1).
[[gnu::always_inline]] inline bool solvePaperPattern(const Mat4& a, const Vec4& b, Vec4* out) {
  const double m00 = a(0, 0), m11 = a(1, 1), m13 = a(1, 3), m20 = a(2, 0), m22 = a(2, 2),
               m31 = a(3, 1), m33 = a(3, 3);
  const bool finite = std::isfinite(m00) && std::isfinite(m11) && std::isfinite(m13) &&
                      std::isfinite(m20) && std::isfinite(m22) && std::isfinite(m31) &&
                      std::isfinite(m33);
  if (!finite || !(m00 > 0.0) || std::abs(m20) > m00 || m11 == 0.0 ||
      std::abs(m31) > std::abs(m11) || m22 == 0.0)
    return false;
  const double l10 = 0.0 / m00, l20 = m20 / m00, l30 = 0.0 / m00;
  const double l21 = 0.0 / m11, l31 = m31 / m11, l32 = 0.0 / m22;
  const double u33 = m33 - l31 * m13;
  if (u33 == 0.0 || !std::isfinite(u33)) return false;
  const double u01 = 0.0, u02 = 0.0, u03 = 0.0, u12 = 0.0, u23 = 0.0;
  // L y = b.
  double y0 = b[0], y1 = b[1], y2 = b[2], y3 = b[3];
  y1 -= l10 * y0;
  y2 -= l20 * y0 + l21 * y1;
  y3 -= l30 * y0 + (l31 * y1 + l32 * y2);
  // U x = y.
  const double x3 = y3 / u33;
  const double x2 = y2 != 0.0 ? y2 / m22 : (y2 - u23 * x3) / m22;
  const double x1 = (y1 - (u12 * x2 + m13 * x3)) / m11;
  const double x0 = y0 != 0.0 ? y0 / m00 : (y0 - (u01 * x1 + (u02 * x2 + u03 * x3))) / m00;
  if (!std::isfinite(x1) || !std::isfinite(x2) || !std::isfinite(x3)) return false;
  *out = Vec4(x0, x1, x2, x3);
  return true;
}

}  // namespace

Vec4 solvePartialPivLu4(const Mat4& a, const Vec4& b) {
  Vec4 x;
  if (hasPaperPattern(a) && solvePaperPattern(a, b, &x)) return x;
  return solveDense(a, b);
}

Vec4 detail::solveWithActuatedRowsHeldFolded(const Eigen::Matrix<double, 2, 4>& swing_rows,
                                             const Vec2& swing_rhs) {
  Mat4 a;
  a.row(0) << 1.0, 0.0, 0.0, 0.0;
  a.row(1) << 0.0, 1.0, 0.0, 0.0;
  a.bottomRows<2>() = swing_rows;
  const Vec4 b(0.0, 0.0, swing_rhs[0], swing_rhs[1]);
  // solvePartialPivLu4 itself, with both helpers inlined here: GCC folds what the constant
  // rows make exact (x / 1.0 is x, 0.0 / 1.0 is +0, the pattern tests on them), which
  // leaves a third of the work, and no operation on the other entries changes.
  Vec4 x;
  if (hasPaperPattern(a) && solvePaperPattern(a, b, &x)) return x;
  return solveDense(a, b);
}

}  // namespace cranelab

#pragma once
// A 4x4 solve by LU with partial pivoting that repeats Eigen 3.4's
// PartialPivLU<Mat4>::solve operation for operation, without its bookkeeping (the
// permutation matrix, the L1 norm kept for rcond(), generic block loops): Eigen's took a
// third of a simulation step. Same pivots (the first largest |entry| of a column), same
// IEEE operations in the same order, so the same bits; tests/core/rigid_body_terms_test.cpp
// compares the two on random, sparse, singular and non-finite matrices.
#include <bit>
#include <cmath>
#include <cstdint>

#include "dynamics/types.h"

namespace cranelab {

/// x with A x = b, as A.partialPivLu().solve(b) gives it.
Vec4 solvePartialPivLu4(const Mat4& a, const Vec4& b);

namespace detail {
/// solveWithActuatedRowsHeld for every matrix (lu4.cpp).
Vec4 solveWithActuatedRowsHeldFolded(const Eigen::Matrix<double, 2, 4>& swing_rows,
                                     const Vec2& swing_rhs);

/// What solvePartialPivLu4 computes for the held system [e0; e1; m20 0 m22 0; 0 m31 0 m33]
/// x = [+0; +0; r2; r3] (the paper model's swing rows), or false when it cannot be said this
/// simply. Inline: a crane at rest solves it at every RK4 stage. Why the bits are the same:
/// with |m20| <= 1 and |m31| <= 1 (no row swap under the unit pivots), m22, m33 finite and
/// nonzero and r2 finite and nonzero, lu4.cpp's solvePaperPattern (m00 = m11 = 1, m13 = +0)
/// has l20 = m20, l31 = m31, l32 = +0 / m22 = +-0 and u33 = m33 - m31 * (+0) = m33, then
///  - y1 = 0 - (+0)(+0) = +0; y2 = r2 - (m20 (+0) + (+0)(+0)) = r2 - (+0) = r2 (a sum of
///    zeros of which one is +0 is +0); y3 = r3 - ((+0)(+0) + (m31 (+0) + l32 r2)) = r3 - (+0)
///    = r3 (l32 r2 = +-0 as r2 is finite);
///  - x3 = r3 / m33, x2 = r2 / m22 (y2 != 0), x1 = (+0 - (0 x2 + (+0) x3)) / 1 = +0 and
///    x0 = (+0 - (0 (+0) + (0 x2 + 0 x3))) / 1 = +0 when x2 and x3 are finite (the products
///    are then zeros, +0 - (+-0) = +0), which the solve requires too.
/// Anything else (r2 = +-0, non-finite values, a pivot swap) takes the full solve.
[[gnu::always_inline]] inline bool solveHeldPaperPattern(double m20, double m22, double m31,
                                                         double m33, double r2, double r3,
                                                         Vec4* out) {
  if (!(std::abs(m20) <= 1.0) || !(std::abs(m31) <= 1.0) || !std::isfinite(m22) ||
      !std::isfinite(m33) || m22 == 0.0 || m33 == 0.0 || r2 == 0.0 || !std::isfinite(r2))
    return false;
  const double x2 = r2 / m22, x3 = r3 / m33;
  if (!std::isfinite(x2) || !std::isfinite(x3)) return false;
  *out = Vec4(0.0, 0.0, x2, x3);
  return true;
}

/// True when the swing rows have the paper model's pattern: +0 (the bits) outside m20, m22,
/// m31 and m33, as PaperModel::swingRows leaves them.
[[gnu::always_inline]] inline bool hasPaperSwingPattern(const Eigen::Matrix<double, 2, 4>& r) {
  return (std::bit_cast<std::uint64_t>(r(0, 1)) | std::bit_cast<std::uint64_t>(r(0, 3)) |
          std::bit_cast<std::uint64_t>(r(1, 0)) | std::bit_cast<std::uint64_t>(r(1, 2))) == 0;
}
}  // namespace detail

/// solvePartialPivLu4 on the system of a crane whose actuated axes are both held: rows
/// q''_x = 0 and q''_theta = 0 (unit rows, +0 right-hand side) above the swing rows. Same
/// bits, less work for the paper model's pattern (stiction.h, bothHeldAcceleration).
inline Vec4 solveWithActuatedRowsHeld(const Eigen::Matrix<double, 2, 4>& swing_rows,
                                      const Vec2& swing_rhs) {
  Vec4 x;
  if (detail::hasPaperSwingPattern(swing_rows) &&
      detail::solveHeldPaperPattern(swing_rows(0, 0), swing_rows(0, 2), swing_rows(1, 1),
                                    swing_rows(1, 3), swing_rhs[0], swing_rhs[1], &x))
    return x;
  return detail::solveWithActuatedRowsHeldFolded(swing_rows, swing_rhs);
}

}  // namespace cranelab

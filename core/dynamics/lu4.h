#pragma once
// A 4x4 solve by LU with partial pivoting that repeats Eigen 3.4's
// PartialPivLU<Mat4>::solve operation for operation, without its bookkeeping (the
// permutation matrix, the L1 norm kept for rcond(), generic block loops): Eigen's took a
// third of a simulation step. Same pivots (the first largest |entry| of a column), same
// IEEE operations in the same order, so the same bits; tests/core/rigid_body_terms_test.cpp
// compares the two on random, sparse, singular and non-finite matrices.
#include "dynamics/types.h"

namespace cranelab {

/// x with A x = b, as A.partialPivLu().solve(b) gives it.
Vec4 solvePartialPivLu4(const Mat4& a, const Vec4& b);

/// solvePartialPivLu4 on the system of a crane whose actuated axes are both held: rows
/// q''_x = 0 and q''_theta = 0 (unit rows, +0 right-hand side) above the swing rows. Same
/// bits, less work for the paper model's pattern (stiction.h, bothHeldAcceleration).
Vec4 solveWithActuatedRowsHeld(const Eigen::Matrix<double, 2, 4>& swing_rows,
                               const Vec2& swing_rhs);

}  // namespace cranelab

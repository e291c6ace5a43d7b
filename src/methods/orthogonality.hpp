#pragma once
// The claim that a rotation matrix is a rotation: R*R^T = I and det R = 1,
// each entry decided exactly by the kernel's IdentityDecider.

#include "methods/matrix_claims.hpp"
#include "methods/rotation.hpp"
#include "trig/decide.hpp"

namespace dc::methods {

/// Two groups: "R*R^T = I" (its nine entries, row by row) and "det(R) = 1".
using OrthogonalityProof = MatrixClaims;

/// Decides each entry of R*R^T = I and det(R) = 1 for `r` (normally from
/// rotation_matrix) with decide_claims(options): each claim has its own work
/// budget, and after one runs out the rest are not attempted. Never throws
/// for hard input: a claim the decider cannot settle is UNPROVED with the
/// reason. Throws trig::InternalError when the normal form and the modular
/// check disagree.
[[nodiscard]] OrthogonalityProof prove_orthogonal(const Matrix3& r,
                                                  const trig::DecideOptions& options);

}  // namespace dc::methods

#pragma once
// The first-order (small-angle) rotation matrix: sin a -> a, cos a -> 1, and
// products of two or more angles dropped. It is exact to first order; the
// neglected terms are of second order in the angles.

#include <vector>

#include <ginac/ginac.h>

#include "methods/matrix_claims.hpp"
#include "methods/rotation.hpp"
#include "trig/decide.hpp"

namespace dc::methods {

/// The first-order matrix of `r`, whose entries must be polynomials in sin
/// and cos of the bare `angles` (as rotation_matrix gives them): every sin a
/// becomes a, every cos a becomes 1, and every term of degree two or more in
/// the angles is dropped. Throws std::invalid_argument for a sin or cos of
/// anything but one of `angles`.
[[nodiscard]] Matrix3 first_order(const Matrix3& r, const std::vector<GiNaC::symbol>& angles);

/// What the kernel can decide about r1 = first_order(r): that r1 and r agree
/// at zero angles, and so do their first partial derivatives with respect to
/// each angle (9 claims "(R1 - R)_ij = 0 at zero angles", then 9 claims
/// "d(R1 - R)_ij/dA = 0 at zero angles" per angle A), all decided by
/// decide_claims(options). That the remainder R - R1 is then of second order
/// is Taylor's theorem, which no claim here states.
[[nodiscard]] MatrixClaims prove_first_order(const Matrix3& r, const Matrix3& r1,
                                             const std::vector<GiNaC::symbol>& angles,
                                             const trig::DecideOptions& options);

}  // namespace dc::methods

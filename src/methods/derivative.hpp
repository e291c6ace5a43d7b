#pragma once
// Partial derivatives of a rotation matrix with respect to one angle, as used
// to linearize the collinearity equations, and a consistency check the
// kernel decides: R*R^T = I for every angle, so its derivative
// dR*R^T + R*dR^T vanishes (dR*R^T is skew-symmetric).

#include <ginac/ginac.h>

#include "methods/matrix_claims.hpp"
#include "methods/rotation.hpp"
#include "trig/budget.hpp"
#include "trig/decide.hpp"

namespace dc::methods {

/// dR/d(angle), entry by entry: GiNaC's diff, then the kernel's normal form
/// (derivatives of sin and cos of rational-linear angles stay in the
/// fragment). Throws trig::BudgetExceeded or trig::OutsideFragment.
[[nodiscard]] Matrix3 derivative(const Matrix3& r, const GiNaC::symbol& angle,
                                 trig::Budget& budget);

/// The nine entries of dR*R^T + R*dR^T = 0, row by row ("(dR*R^T + R*dR^T)_12
/// = 0"), decided by decide_claims(options). For an orthogonal R and its true
/// derivative all are PROVED; a wrong dR fails (it is not a formality: the
/// identity uses every entry of dR).
[[nodiscard]] MatrixClaims prove_derivative_skew(const Matrix3& r, const Matrix3& dr,
                                                 const trig::DecideOptions& options);

}  // namespace dc::methods

#pragma once
// Identities about matrices, entry by entry, each decided exactly by the
// kernel's IdentityDecider: the common shape of the orthogonality proof, the
// derivative's skew-symmetry check, the small-angle check and the structure
// the inverse formulas read.

#include <optional>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "trig/decide.hpp"
#include "trig/verdict.hpp"

namespace dc::methods {

/// One identity lhs = rhs about a matrix, with the decider's verdict on it.
struct MatrixClaim {
  std::string statement;  ///< e.g. "(R*R^T)_12 = 0", "det(R) = 1"
  GiNaC::ex lhs;          ///< unsimplified, as built from the matrix entries
  GiNaC::ex rhs;
  /// nullopt when not attempted because an earlier claim ran out of work
  /// budget (the claims of one matrix cost about the same).
  std::optional<trig::IdentityVerdict> verdict;
};

/// Claims decided in order.
struct MatrixClaims {
  std::vector<MatrixClaim> claims;
  /// The claim whose budget ran out, when the rest were not attempted.
  std::optional<std::string> stopped_at;
  /// True when every claim was attempted and PROVED (and there is at least one).
  [[nodiscard]] bool all_proved() const;
};

/// True when `v` is UNPROVED because the normal form ran out of work budget.
[[nodiscard]] bool ran_out_of_work_budget(const trig::IdentityVerdict& v);

/// Decides each claim with IdentityDecider(options), each with its own work
/// budget of options.work_units. After a claim runs out of budget the
/// remaining ones are not attempted (verdict nullopt, stopped_at set): they
/// would run out too, each after the same wasted work. Never throws for hard
/// input; throws trig::InternalError when the normal form and the modular
/// check disagree.
[[nodiscard]] MatrixClaims decide_claims(std::vector<MatrixClaim> claims,
                                         const trig::DecideOptions& options);

}  // namespace dc::methods

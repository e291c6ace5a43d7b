#pragma once
// The decided claims of `derivcheck matrix` (methods::MatrixClaims) in text
// and JSON: one line or object per claim, and the summary with its verdict,
// all read from the claims as methods decided and grouped them.

#include <cstddef>
#include <functional>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "methods/matrix_claims.hpp"
#include "trig/verdict.hpp"

namespace dc::report {

constexpr const char* matrix_budget_hint =
    "raise the work budget with --max-work, or use --method modular for a randomized test";

/// How a list of claims is introduced and summed up in text.
struct ClaimsText {
  std::string heading;  ///< "orthogonality, decided exactly by the trig normal form:"
  std::string summary;  ///< "R*R^T = I and det(R) = 1"
  std::string hint = matrix_budget_hint;
};

/// "STATEMENT: VERDICT" and, unless PROVED, why (or the counterexample).
[[nodiscard]] std::string claim_line(const methods::MatrixClaim& c, const std::string& statement);

/// "summary: ...: VERDICT (k of n claims proved)", and a hint when the work
/// budget ran out.
void write_claims_summary(std::ostream& out, const methods::MatrixClaims& claims,
                          const ClaimsText& text);

/// The heading, one line per claim, then the summary.
void write_claims_text(std::ostream& out, const methods::MatrixClaims& claims,
                       const ClaimsText& text);

/// {"statement", "verdict", "reason"} and the counterexample of a REFUTED claim.
[[nodiscard]] nlohmann::ordered_json claim_json(const methods::MatrixClaim& c,
                                                const std::string& statement);

using StatementOf = std::function<std::string(const methods::MatrixClaim&)>;

/// {"claim", "method", "verdict", "claims"}, each claim as `statement_of`
/// states it (default: the claim's own statement).
[[nodiscard]] nlohmann::ordered_json claims_json(
    const methods::MatrixClaims& claims, const std::string& claim_name,
    const StatementOf& statement_of = [](const methods::MatrixClaim& c) { return c.statement(); });

}  // namespace dc::report

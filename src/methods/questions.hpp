#pragma once
// Which decided claims answer which question: the grouping a summary counts
// ("k of n claims proved"), as explicit data beside the claims, each
// question's verdict by trig::combine.

#include <string>
#include <vector>

#include "methods/inverse.hpp"
#include "methods/matrix_claims.hpp"
#include "trig/verdict.hpp"

namespace dc::methods {

/// One question and the claims that answer it (pointers into the decided
/// claims it was made from, which must outlive it).
struct Question {
  std::string statement;
  std::vector<const MatrixClaim*> claims;
  /// trig::combine of the claims' verdicts (UNPROVED for none).
  [[nodiscard]] trig::Verdict verdict() const;
};

/// Each group of `claims` as one question.
[[nodiscard]] std::vector<Question> group_questions(const MatrixClaims& claims);

/// Each claim of `claims` as its own question.
[[nodiscard]] std::vector<Question> claim_questions(const MatrixClaims& claims);

/// The questions the inverse formulas answer: each entry they read (the
/// structure, and both entries of each gimbal case) on its own, and each
/// gimbal case's invariance (nine entries) as one.
[[nodiscard]] std::vector<Question> inverse_questions(const InverseFormulas& f);

/// How many of `questions` are PROVED.
[[nodiscard]] std::size_t proved_questions(const std::vector<Question>& questions);

}  // namespace dc::methods

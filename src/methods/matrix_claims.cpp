#include "methods/matrix_claims.hpp"

#include <algorithm>
#include <utility>

namespace dc::methods {

bool MatrixClaims::all_proved() const {
  return !claims.empty() && std::all_of(claims.begin(), claims.end(), [](const MatrixClaim& c) {
    return c.verdict && c.verdict->proved();
  });
}

bool ran_out_of_work_budget(const trig::IdentityVerdict& v) {
  return v.unproved_cause() == trig::UnprovedCause::work_budget;
}

MatrixClaims decide_claims(std::vector<MatrixClaim> claims, const trig::DecideOptions& options) {
  MatrixClaims result;
  result.claims = std::move(claims);
  const trig::IdentityDecider decider(options);
  for (MatrixClaim& claim : result.claims) {
    claim.verdict = decider.decide(claim.lhs, claim.rhs);
    if (ran_out_of_work_budget(*claim.verdict)) {
      result.stopped_at = claim.statement;
      break;
    }
  }
  return result;
}

}  // namespace dc::methods

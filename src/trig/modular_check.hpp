#pragma once
// Independent cross-check of an identity by evaluation in Z/pZ (docs/architecture.md, "The kernel's
// mathematics"). With t = tan(u/2): cos u = (1 - t^2)/(1 + t^2), sin u = 2t/(1 + t^2), at random t.
// This path shares no code with the normal form, and reads the tree of what was written
// (expr/syntax.hpp), never GiNaC's evaluated form.

#include <cstddef>
#include <cstdint>
#include <string>

#include <cln/integer.h>

#include "expr/syntax.hpp"
#include "trig/budget.hpp"

namespace dc::trig {

struct ModularCheck {
  enum class Outcome {
    zero_at_all_points,  ///< lhs - rhs vanished at every point tested
    nonzero,             ///< a point where lhs - rhs != 0: the identity is false
    not_evaluable,       ///< outside what the evaluator handles; see detail
  };
  Outcome outcome = Outcome::not_evaluable;
  int points = 0;              ///< points at which both sides were defined
  std::size_t prime_bits = 0;  ///< bit length of the prime p
  cln::cl_I prime = 0;         ///< p itself: random, the same for a run's checks but for radicands
                               ///< that have no square root mod the run's prime
  std::string detail;          ///< why not evaluable, or the nonzero point
  /// Distinct radicands of square roots of non-constants; with any, a point
  /// passes when some choice of their roots (one sign each) gives zero.
  std::size_t root_classes = 0;
};

/// Evaluates lhs - rhs at `points` random points modulo the run's random
/// prime (chosen, tested and given its roots of 2 and 3 once per process), the points drawn from
/// `seed` and the run's seed. Points where a written divisor vanishes are
/// skipped and replaced; sqrt(b)^(2n) is read as b^n, its value where b >= 0.
/// A nonzero value proves the identity false; zero at k points makes a false
/// identity of degree d survive with probability at most (d/p)^k. Each
/// point is charged to `budget` when given (BudgetExceeded propagates).
[[nodiscard]] ModularCheck modular_check(const expr::SyntaxTree& lhs, const expr::SyntaxTree& rhs,
                                         std::uint64_t seed, int points = 4,
                                         Budget* budget = nullptr);

/// Chooses the run's prime now rather than at the first check, so that the
/// worker processes forked after this share it: one prime per run.
void prepare_run_prime();

/// How many times this process has chosen the run's prime: 1 once any
/// modular_check has run, and never more (for the tests of that promise).
[[nodiscard]] std::size_t run_prime_choices();

/// log2 of the union bound on a run: the probability that any of `claims`
/// false identities of degree at most `degree` (in the t of all symbols,
/// after clearing denominators) is zero at all `points` random points
/// modulo a prime of `prime_bits` bits is at most claims * (degree /
/// 2^(prime_bits - 1))^points (Schwartz-Zippel for each claim, one prime for
/// all). README, "The second check".
[[nodiscard]] double survival_bound_log2(std::uint64_t claims, std::uint64_t degree, int points,
                                         std::size_t prime_bits);

/// modular_check() of expressions the kernel built itself, read off their
/// GiNaC form (expr::syntax_of): for tests and for computed expressions.
[[nodiscard]] ModularCheck modular_check(const GiNaC::ex& lhs, const GiNaC::ex& rhs,
                                         std::uint64_t seed, int points = 4,
                                         Budget* budget = nullptr);

}  // namespace dc::trig

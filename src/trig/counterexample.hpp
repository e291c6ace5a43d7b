#pragma once
// Finding a point where two sides of a refuted identity differ: first at
// angles that are multiples of 15 degrees, then at rational points of the
// unit circle (tan(u/2) rational), where the normal form can be evaluated
// exactly; values are shown to 50 significant digits.

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <ginac/ginac.h>

#include "trig/angles.hpp"
#include "trig/budget.hpp"
#include "trig/trig_poly.hpp"
#include "trig/verdict.hpp"

namespace dc::trig::detail {

using DegreeDomain = std::map<std::string, std::pair<GiNaC::numeric, GiNaC::numeric>>;

/// What a point must satisfy: polynomials exactly nonzero there (the
/// difference, denominators, written divisors), >= 0 (written radicands, as
/// numerator * denominator), > 0 (for a point inside a side's domain).
struct PointConditions {
  std::vector<const TrigPoly*> nonzero;
  std::vector<const TrigPoly*> nonnegative;
  std::vector<const TrigPoly*> positive;
  /// Adjoined square roots: the free slot of s and the polynomial s^2
  /// equals. At a point s is the nonnegative root, exactly; a point where
  /// that root is not in Q(sqrt 2, sqrt 3, ...) is not used.
  std::vector<std::pair<std::size_t, const TrigPoly*>> roots{};
  /// Only points inside the domain: the normal form read a sign there.
  bool inside_domain = false;
};

/// A point satisfying `conditions` (the difference among `nonzero`),
/// preferring points inside `domain`, with both sides shown to enough
/// digits to see them differ; nullopt if no candidate qualifies. Charges
/// `budget` per candidate (BudgetExceeded propagates).
[[nodiscard]] std::optional<Counterexample> find_exact_counterexample(
    const AngleBasis& basis, const PointConditions& conditions, const GiNaC::ex& lhs,
    const GiNaC::ex& rhs, const DegreeDomain& domain, Budget& budget);

/// A point satisfying `conditions`, for showing that a side is defined
/// somewhere; nullopt if no candidate qualifies.
[[nodiscard]] std::optional<std::vector<AngleValue>> find_defined_point(
    const AngleBasis& basis, const PointConditions& conditions, const DegreeDomain& domain,
    Budget& budget);

/// A point where every divisor is clearly nonzero, every radicand clearly
/// positive, and lhs and rhs differ at high precision (up to 3,840 digits).
/// For when the normal form was not computed; the point is not exact.
[[nodiscard]] std::optional<Counterexample> find_numeric_counterexample(
    const GiNaC::ex& lhs, const GiNaC::ex& rhs, const DegreeDomain& domain,
    const std::vector<GiNaC::ex>& divisors, const std::vector<GiNaC::ex>& radicands,
    Budget& budget);

/// x to `digits` significant digits, e.g. "0.75000000000000000000" or
/// "-1.2500000000000000000e-31"; "0" for zero.
[[nodiscard]] std::string format_significant(const GiNaC::numeric& x, int digits);

}  // namespace dc::trig::detail

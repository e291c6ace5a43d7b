#include "trig/decide.hpp"

#include <algorithm>

#include "expr/printer.hpp"
#include "trig/angles.hpp"
#include "trig/converter.hpp"
#include "trig/counterexample.hpp"
#include "trig/fault_seam.hpp"
#include "trig/internal_error.hpp"
#include "trig/modular_check.hpp"
#include "trig/outside_fragment.hpp"
#include "trig/structural_hash.hpp"

namespace dc::trig {
namespace {

std::string modular_summary(const ModularCheck& m) {
  const std::string prime = " mod a " + std::to_string(m.prime_bits) + "-bit prime";
  if (m.outcome == ModularCheck::Outcome::nonzero) {
    return "the independent modular check (random points" + prime + ")";
  }
  return "the independent modular check at " + std::to_string(m.points) + " random points" + prime;
}

// Side conditions in the order of their printed text, not GiNaC's.
std::vector<GiNaC::ex> sorted(std::vector<GiNaC::ex> conditions) {
  const expr::SymbolTable by_name;
  std::vector<std::pair<std::string, GiNaC::ex>> keyed;
  for (const auto& c : conditions) keyed.emplace_back(expr::print(c, by_name), c);
  std::sort(keyed.begin(), keyed.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  conditions.clear();
  for (auto& [text, c] : keyed) conditions.push_back(c);
  return conditions;
}

}  // namespace

IdentityVerdict IdentityDecider::decide(const GiNaC::ex& lhs, const GiNaC::ex& rhs) const {
  IdentityVerdict v;
  Budget budget(options_.work_units, options_.pool);
  AngleBasis basis;
  std::optional<detail::Fraction> left, right;
  std::optional<TrigPoly> difference;
  std::string normal_form_failure;
  try {
    basis.scan(lhs);
    basis.scan(rhs);
    detail::Converter converter(basis, budget);
    left = converter.convert(lhs);
    right = converter.convert(rhs);
    v.side_conditions_ = sorted(converter.side_conditions());
    // lhs = rhs  <=>  N_l D_r - N_r D_l = 0, the ring being an integral domain.
    TrigPoly d = multiply(left->numerator, right->denominator, budget);
    d -= multiply(right->numerator, left->denominator, budget);
    if (fault_seam::normal_form_fault_injected()) d = TrigPoly(d.ring());
    difference = std::move(d);
    v.left_ = NormalForm{basis.to_ex(left->numerator), basis.to_ex(left->denominator),
                         v.side_conditions_};
    v.right_ = NormalForm{basis.to_ex(right->numerator), basis.to_ex(right->denominator),
                          v.side_conditions_};
    v.difference_ = basis.to_ex(*difference);
  } catch (const OutsideFragment& e) {
    v.verdict_ = Verdict::unproved;
    v.cause_ = UnprovedCause::outside_fragment;
    v.reason_ = e.what();
    return v;
  } catch (const BudgetExceeded& e) {
    normal_form_failure = e.what();
  }

  const std::uint64_t seed =
      detail::structural_hash(lhs) * 31 + detail::structural_hash(rhs) + 0x5eed;
  const ModularCheck modular = modular_check(lhs, rhs, seed, options_.modular_points);
  const bool modular_zero = modular.outcome == ModularCheck::Outcome::zero_at_all_points;
  const bool modular_nonzero = modular.outcome == ModularCheck::Outcome::nonzero;

  if (!difference) {
    // The normal form gave up; only the modular check can still refute.
    if (modular_nonzero) {
      v.verdict_ = Verdict::refuted;
      v.reason_ = "the normal form exceeded its budget (" + normal_form_failure + "), but " +
                  modular_summary(modular) + " found a point where the sides differ (" +
                  modular.detail + "), which refutes the identity exactly";
      v.counterexample_ = detail::find_numeric_counterexample(lhs, rhs, options_.domain_degrees);
      return v;
    }
    v.verdict_ = Verdict::unproved;
    v.cause_ = UnprovedCause::work_budget;
    v.reason_ = normal_form_failure;
    if (modular_zero) {
      v.reason_ +=
          "; " + modular_summary(modular) + " found the sides equal (evidence, not a proof)";
    }
    return v;
  }

  if (difference->is_zero()) {
    if (modular_nonzero) {
      throw InternalError("the normal form proves the identity but " + modular_summary(modular) +
                          " refutes it (" + modular.detail + ")");
    }
    if (!modular_zero) {
      v.verdict_ = Verdict::unproved;
      v.cause_ = UnprovedCause::cross_check_failed;
      v.reason_ =
          "the normal forms agree, but the independent modular cross-check could not run: " +
          modular.detail;
      return v;
    }
    v.verdict_ = Verdict::proved;
    v.reason_ = "exact normal forms agree, and " + modular_summary(modular) + " agrees";
    return v;
  }

  if (modular_zero) {
    throw InternalError("the normal form refutes the identity but " + modular_summary(modular) +
                        " found no difference");
  }
  v.verdict_ = Verdict::refuted;
  v.reason_ = "the exact normal forms differ";
  if (modular_nonzero) v.reason_ += ", and " + modular_summary(modular) + " agrees";
  v.counterexample_ = detail::find_exact_counterexample(
      basis, *difference, left->denominator, right->denominator, lhs, rhs, options_.domain_degrees);
  if (!v.counterexample_) {
    v.counterexample_ = detail::find_numeric_counterexample(lhs, rhs, options_.domain_degrees);
  }
  return v;
}

}  // namespace dc::trig

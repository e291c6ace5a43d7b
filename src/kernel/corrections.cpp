#include "kernel/corrections.hpp"

#include "expr/bounded_expand.hpp"
#include "trig/angles.hpp"
#include "trig/outside_fragment.hpp"
#include "trig/structural_hash.hpp"

namespace dc::kernel::detail {
namespace {

void add_unique(std::vector<GiNaC::ex>& list, const GiNaC::ex& candidate, const GiNaC::ex& value) {
  // Too large to expand (a power of a sum, say): no suggestion from it.
  const auto c = expr::bounded_expand(candidate);
  const auto v = expr::bounded_expand(value);
  if (!c || !v || c->is_equal(*v)) return;
  for (const auto& known : list)
    if (known.is_equal(*c)) return;
  list.push_back(*c);
}

}  // namespace

std::vector<GiNaC::ex> value_slips(const GiNaC::ex& value,
                                   const std::vector<GiNaC::symbol>& angles) {
  std::vector<GiNaC::ex> slips;
  GiNaC::ex constant = 0;
  GiNaC::ex varying = value;
  try {
    const trig::LinearAngle l = trig::linear_angle(value);
    constant = GiNaC::Pi * GiNaC::numeric(cln::cl_N(l.pi_multiple));
    varying = expr::expand_or_keep(value - constant);
  } catch (const trig::OutsideFragment&) {
    // Not linear: only the whole-value slips below.
  }
  const GiNaC::ex quarter = GiNaC::Pi / 2;
  const GiNaC::ex half = GiNaC::Pi;
  for (const GiNaC::ex& c : {constant - varying,          // 90 - x for 90 + x
                             half - value,                // the supplement
                             quarter - value,             // the complement
                             varying, quarter + varying,  // a quarter turn dropped or added
                             quarter - varying, half - varying, half + varying, -value,
                             value - half, value + quarter, value - quarter}) {
    add_unique(slips, c, value);
  }
  // Another angle in place of one: phi for kappa.
  for (const auto& from : angles) {
    if (!value.has(from)) continue;
    for (const auto& to : angles) {
      if (from.is_equal(to)) continue;
      const GiNaC::ex swapped = value.subs(GiNaC::exmap{{from, to}});
      add_unique(slips, swapped, value);
      add_unique(slips, constant - expr::expand_or_keep(swapped - constant), value);
    }
  }
  return slips;
}

std::vector<GiNaC::ex> sign_slips(const GiNaC::ex& sum) {
  std::vector<GiNaC::ex> slips;
  if (GiNaC::is_a<GiNaC::add>(sum)) {
    // In a stable order: the first that proves is the suggestion, and the
    // work spent finding it counts toward the file's total.
    for (const GiNaC::ex& term : trig::operands_in_stable_order(sum))
      add_unique(slips, sum - 2 * term, sum);
  }
  add_unique(slips, -sum, sum);
  return slips;
}

}  // namespace dc::kernel::detail

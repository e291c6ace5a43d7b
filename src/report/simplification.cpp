#include "report/simplification.hpp"

#include <algorithm>
#include <map>

#include "expr/bounded_expand.hpp"
#include "expr/printer.hpp"
#include "trig/angles.hpp"
#include "trig/budget.hpp"
#include "trig/normal_form.hpp"

namespace dc::report {
namespace {

std::string identity_name(const cln::cl_RA& pi_multiple) {
  const cln::cl_RA m = cln::abs(pi_multiple);
  if (m == cln::cl_RA(1) / 2) return "a quarter turn: cos(90° ± x) = ∓sin x, sin(90° ± x) = cos x";
  if (m == 1) return "a half turn: cos(180° ± x) = -cos x, sin(180° ± x) = ∓sin x";
  return "the angle-sum formulas with exact values at multiples of 15°";
}

void collect(const GiNaC::ex& e, std::map<std::string, Rewrite>& found) {
  if (GiNaC::is_a<GiNaC::function>(e)) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    if (name == "sin" || name == "cos") {
      try {
        const trig::LinearAngle angle = trig::linear_angle(e.op(0));
        if (!cln::zerop(angle.pi_multiple)) {
          trig::Budget budget;
          const GiNaC::ex to = trig::simplify(e, budget);
          // Keyed by the printed form: a deterministic order, one entry each.
          found.emplace(expr::describe(e), Rewrite{e, to, identity_name(angle.pi_multiple)});
        }
      } catch (const std::exception&) {
        // Not a linear angle or too large: shown unsimplified.
      }
      return;
    }
  }
  for (std::size_t i = 0; i < e.nops(); ++i) collect(e.op(i), found);
}

}  // namespace

Simplification simplify_instance(const GiNaC::ex& instance) {
  std::map<std::string, Rewrite> found;
  collect(instance, found);
  Simplification s;
  GiNaC::exmap substitution;
  for (auto& [key, rewrite] : found) {
    substitution[rewrite.from] = rewrite.to;
    s.rewrites.push_back(std::move(rewrite));
  }
  s.rewritten = expr::expand_or_keep(instance.subs(substitution));
  return s;
}

}  // namespace dc::report

#include "kernel/instance_rewrites.hpp"

#include <map>
#include <string>

#include "expr/bounded_expand.hpp"
#include "expr/printer.hpp"
#include "trig/angles.hpp"
#include "trig/budget.hpp"
#include "trig/normal_form.hpp"

namespace dc::kernel::detail {
namespace {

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
          found.emplace(expr::describe(e), Rewrite{e, to, angle.pi_multiple});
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

InstanceRewrites rewrite_instance(const Context& context, const GiNaC::ex& instance) {
  std::map<std::string, Rewrite> found;
  collect(instance, found);
  InstanceRewrites result;
  if (found.empty()) return result;
  GiNaC::exmap substitution;
  for (auto& [key, rewrite] : found) {
    if (!context.decide_display(rewrite.from, rewrite.to).proved()) return {};
    substitution[rewrite.from] = rewrite.to;
    result.rewrites.push_back(std::move(rewrite));
  }
  const GiNaC::ex rewritten = expr::expand_or_keep(instance.subs(substitution));
  if (!context.decide_display(instance, rewritten).proved()) return {};
  result.rewritten = rewritten;
  return result;
}

}  // namespace dc::kernel::detail

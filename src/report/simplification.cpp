#include "report/simplification.hpp"

namespace dc::report {
namespace {

std::string identity_name(const cln::cl_RA& pi_multiple) {
  const cln::cl_RA m = cln::abs(pi_multiple);
  if (m == cln::cl_RA(1) / 2) return "a quarter turn: cos(90° ± x) = ∓sin x, sin(90° ± x) = cos x";
  if (m == 1) return "a half turn: cos(180° ± x) = -cos x, sin(180° ± x) = ∓sin x";
  return "the angle-sum formulas with exact values at multiples of 15°";
}

}  // namespace

Simplification simplification_of(const kernel::StepResult& step) {
  Simplification s;
  if (!step.rewritten()) return s;
  for (const auto& r : step.rewrites())
    s.rewrites.push_back(Rewrite{r.from, r.to, identity_name(r.pi_multiple)});
  s.rewritten = *step.rewritten();
  return s;
}

}  // namespace dc::report

#pragma once
// The simplification of a rule instance, step by step, for the report: each
// sin or cos of a shifted angle rewritten by its exact value, then the sum.
// Only the lines the kernel proved (kernel::StepResult::rewrites) are shown.

#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "kernel/results.hpp"

namespace dc::report {

struct Rewrite {
  GiNaC::ex from;        ///< e.g. cos(90deg + phi)
  GiNaC::ex to;          ///< e.g. -sin(phi)
  std::string identity;  ///< words: "a quarter turn: cos(90° + x) = -sin x"
};

struct Simplification {
  std::vector<Rewrite> rewrites;
  GiNaC::ex rewritten;  ///< the instance with every rewrite applied
};

/// The kernel's proved rewrites of the step's shifted sines and cosines, in
/// its order, worded. Empty when nothing is shifted (or nothing was proved).
[[nodiscard]] Simplification simplification_of(const kernel::StepResult& step);

}  // namespace dc::report

#pragma once
// Where each side of an identity is defined, read from what was written
// (expr/syntax.hpp), not from GiNaC's evaluated form, which has already
// cancelled a/a to 1 and sqrt(a)^2 to a.

#include <vector>

#include <ginac/ginac.h>

#include "expr/source_position.hpp"
#include "expr/syntax.hpp"

namespace dc::trig {

/// A divisor (must be nonzero) or a radicand (must be >= 0) of one side.
struct WrittenCondition {
  GiNaC::ex value;                ///< GiNaC's value of the divisor or radicand
  expr::SourcePosition position;  ///< where it is written ({0, 0}: built by the kernel)
  bool left = true;               ///< on the left side, else the right
};

struct WrittenDomain {
  /// `a / b` gives b; b^-n gives b; tan(a) gives cos(a). In the order written.
  std::vector<WrittenCondition> divisors;
  /// sqrt(r) and r^(k/2) give r, when r is not a constant.
  std::vector<WrittenCondition> radicands;
};

/// The divisors and non-constant radicands written in lhs and rhs.
[[nodiscard]] WrittenDomain written_domain(const expr::SyntaxTree& lhs,
                                           const expr::SyntaxTree& rhs);

}  // namespace dc::trig

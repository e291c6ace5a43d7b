#pragma once
// The expression as written: our own tree of the source, kept beside the
// GiNaC expression the parser builds. GiNaC evaluates as it builds (a/a is 1,
// sqrt(a)^2 is a, whatever a is), so what a side divides by and takes roots
// of can only be read here (docs/architecture.md, "Domains"). The modular
// check evaluates this tree, not GiNaC's, so that GiNaC's evaluation cannot
// pass both of the kernel's checks.

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include <cln/integer.h>
#include <cln/rational.h>
#include <ginac/ginac.h>

#include "expr/source_position.hpp"

namespace dc::expr {

struct SyntaxNode;
/// Shared and immutable: subtrees are never changed once built.
using SyntaxTree = std::shared_ptr<const SyntaxNode>;

struct SyntaxNode {
  enum class Kind {
    number,      ///< `number`, an exact rational (decimals and degrees included)
    symbol,      ///< `symbol`
    pi,          ///< the constant pi
    sum,         ///< operands added
    product,     ///< operands multiplied
    negate,      ///< -operand
    reciprocal,  ///< 1/operand: written as a divisor, `a / b`
    power,       ///< operands[0] ^ operands[1]
    sin,
    cos,
    tan,
    sqrt,
  };
  SyntaxNode() = default;
  SyntaxNode(const SyntaxNode&) = default;
  SyntaxNode& operator=(const SyntaxNode&) = default;
  /// Frees deep trees without deep recursion.
  ~SyntaxNode();

  Kind kind = Kind::number;
  /// Where the node's text starts; {0, 0} for a node the kernel built.
  SourcePosition position{0, 0};
  cln::cl_RA number = 0;
  GiNaC::ex symbol;
  std::vector<SyntaxTree> operands;
  /// GiNaC's value of this subtree, as the parser built it. For the normal
  /// form and for printing a divisor; never read by the modular check.
  GiNaC::ex value;
};

/// An expression as parsed: GiNaC's value and the tree of what was written.
struct Parsed {
  GiNaC::ex value;
  SyntaxTree syntax;
};

[[nodiscard]] SyntaxTree make_number(const cln::cl_RA& number, SourcePosition at, GiNaC::ex value);
[[nodiscard]] SyntaxTree make_node(SyntaxNode::Kind kind, std::vector<SyntaxTree> operands,
                                   SourcePosition at, GiNaC::ex value);

/// A tree for an expression the kernel computed itself (a construction's
/// cosine, a matrix product): read off GiNaC's expression, which for those
/// is the truth. Throws std::invalid_argument for what the syntax cannot
/// hold (a float, a function other than sin, cos, tan).
[[nodiscard]] SyntaxTree syntax_of(const GiNaC::ex& e);

/// A parsed value with its tree read off GiNaC's (see syntax_of).
[[nodiscard]] Parsed parsed_of(const GiNaC::ex& e);

}  // namespace dc::expr

namespace dc::expr {

/// The exact value of a subtree that holds only numbers (no symbol, pi or
/// function), folded from the tree itself; nullopt otherwise, or when it
/// divides by zero or takes a fractional power.
[[nodiscard]] std::optional<cln::cl_RA> rational_constant(const SyntaxNode& e);

}  // namespace dc::expr

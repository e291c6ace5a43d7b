#pragma once
// Deterministic printing. GiNaC orders terms by hash values that change from
// run to run (docs/architecture.md, "Reports"), so every expression we print goes through this
// printer, whose order depends only on structure, names and declaration order.

#include <string>

#include <ginac/ginac.h>

#include "expr/symbol_table.hpp"

namespace dc::expr {

enum class Syntax {
  text,    ///< our expression syntax; parse_expression reads it back
  latex,   ///< amsmath
  c,       ///< C99 expression over double (math.h)
  python,  ///< Python 3 expression using the math module
};

struct PrintOptions {
  Syntax syntax = Syntax::text;
  /// Print rational multiples of pi inside sin/cos/tan arguments in degrees
  /// (`cos(90deg + phi)`), as the paper writes them. Text and LaTeX only.
  bool degrees_in_angles = true;
  /// The expression is itself an angle (a claimed side, say): print its
  /// multiples of pi in degrees too, "90deg - phi".
  bool as_angle = false;
};

/// Prints `e`. Terms of a sum go by degree, then by the declaration order of
/// their symbols; factors of a product go coefficient first, then by symbol
/// order. Throws std::invalid_argument for an object outside our syntax
/// (e.g. a floating-point number or a GiNaC function we never create).
[[nodiscard]] std::string print(const GiNaC::ex& e, const SymbolTable& symbols,
                                const PrintOptions& options = {});

/// Text for messages: print() in text syntax with symbols in name order, or,
/// for an object outside our syntax, GiNaC's own notation.
[[nodiscard]] std::string describe(const GiNaC::ex& e);

}  // namespace dc::expr

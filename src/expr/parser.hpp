#pragma once
// Our own recursive-descent parser, straight to GiNaC expressions. GiNaC's
// parser crashes on `sin()`, overflows the stack on deep nesting, reports
// column 0 and accepts every GiNaC function (docs/architecture.md, "What we measured about GiNaC").
//
// Grammar (docs/architecture.md, "The command-line contract"):
//   expr    := term (('+' | '-') term)*
//   term    := unary (('*' | '/') unary)*
//   unary   := ('+' | '-') unary | power
//   power   := primary ('^' unary)?          -- right-associative: 2^3^2 = 2^9
//   primary := number ['deg' | '°'] | 'pi' | 'π' | identifier
//            | function '(' expr ')' | '(' expr ')'
//   function:= sin | cos | tan | sqrt
// Numbers are integers or decimals ("1.5" is exactly 3/2). Greek letters
// ω φ ϕ κ θ … are read as their names (omega, phi, phi, kappa, theta, …).

#include <string_view>

#include <ginac/ginac.h>

#include "expr/limits.hpp"
#include "expr/source_position.hpp"
#include "expr/symbol_table.hpp"
#include "expr/syntax.hpp"

namespace dc::expr {

/// Parses `text` into an exact GiNaC expression over `symbols`, with the
/// tree of what was written (expr/syntax.hpp), from which divisors and
/// radicands are read. `origin` is the position of text's first character in
/// its file, so errors inside a string of a derivation file point into that
/// file. Throws SourceError (with the position) on any syntax error, unknown
/// name, limit hit, or arithmetic error such as a division by zero.
[[nodiscard]] Parsed parse_written(std::string_view text, SymbolTable& symbols,
                                   const Limits& limits = {}, SourcePosition origin = {});

/// parse_written(...).value, for callers that need no domain.
[[nodiscard]] GiNaC::ex parse_expression(std::string_view text, SymbolTable& symbols,
                                         const Limits& limits = {}, SourcePosition origin = {});

}  // namespace dc::expr

// Fuzz target: the expression parser on arbitrary bytes, with an open symbol
// table (the prove command) and a closed one (derivation files). Whatever
// parses must print in every syntax, read back to the same value, and go
// through the decider without an internal error. A SourceError is the only
// way to reject input.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include <ginac/ginac.h>

#include "expr/parser.hpp"
#include "expr/printer.hpp"
#include "fuzz_support.hpp"
#include "trig/decide.hpp"
#include "trig/internal_error.hpp"

namespace {

using namespace dc;

// Printed text is read back with room to spare: printing adds parentheses
// (x^x^x is printed x^(x^x)) and writes computed numbers out in full.
expr::Limits reading_back_limits() {
  expr::Limits limits;
  limits.max_depth = 4 * limits.max_depth;
  limits.max_literal_digits = 2 * limits.max_number_digits;
  limits.max_expression_bytes = 64 * limits.max_expression_bytes;
  limits.max_number_digits = 2 * limits.max_number_digits;
  return limits;
}

std::optional<GiNaC::ex> parse(std::string_view text, expr::SymbolTable& symbols,
                               const expr::Limits& limits = {}) {
  try {
    return expr::parse_expression(text, symbols, limits);
  } catch (const expr::SourceError&) {
    return std::nullopt;
  }
}

trig::IdentityVerdict decide(const GiNaC::ex& lhs, const GiNaC::ex& rhs) {
  trig::DecideOptions options;
  options.work_units = fuzz::fuzz_work_units;
  try {
    return trig::IdentityDecider(options).decide(lhs, rhs);
  } catch (const trig::InternalError& e) {
    fuzz::finding("the decider's normal form and modular check disagree", e.what());
  }
}

void print_every_syntax(const GiNaC::ex& e, const expr::SymbolTable& symbols) {
  for (const expr::Syntax syntax :
       {expr::Syntax::text, expr::Syntax::latex, expr::Syntax::c, expr::Syntax::python}) {
    expr::PrintOptions options;
    options.syntax = syntax;
    try {
      (void)expr::print(e, symbols, options);
    } catch (const std::invalid_argument& error) {
      fuzz::finding("the printer rejects a parsed expression", error.what());
    }
  }
}

void check_parsed(const GiNaC::ex& e, expr::SymbolTable& symbols) {
  print_every_syntax(e, symbols);
  const std::string text = expr::print(e, symbols);
  const auto read_back = parse(text, symbols, reading_back_limits());
  if (!read_back) fuzz::finding("printed text does not parse", text);
  if (decide(e, *read_back).verdict() == trig::Verdict::refuted) {
    fuzz::finding("printing changed the value", text);
  }
  (void)decide(e, 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::as_text(data, size);

  expr::SymbolTable open_table(true);
  if (const auto e = parse(text, open_table)) check_parsed(*e, open_table);

  expr::SymbolTable closed_table(false);
  for (const char* name : {"omega", "phi", "kappa", "x", "y"}) (void)closed_table.declare(name);
  if (const auto e = parse(text, closed_table)) check_parsed(*e, closed_table);
  return 0;
}

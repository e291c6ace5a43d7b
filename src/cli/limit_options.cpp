#include "cli/limit_options.hpp"

namespace dc::cli {

void add_limit_options(CLI::App& command, LimitOptions& options) {
  auto& l = options.limits;
  // Deeper nesting than this would overflow the parser's stack.
  command.add_option("--max-depth", l.max_depth, "Maximum nesting depth of an expression")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, std::size_t{4096}))
      ->group("Limits");
  command
      .add_option("--max-literal-digits", l.max_literal_digits,
                  "Maximum digits in one number literal")
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->group("Limits");
  command.add_option("--max-exponent", l.max_exponent, "Maximum |n| of a numeric exponent")
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->group("Limits");
  command
      .add_option("--max-expression-bytes", l.max_expression_bytes,
                  "Maximum size of one expression in bytes")
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->group("Limits");
  command
      .add_option("--max-number-digits", l.max_number_digits,
                  "Maximum digits of an exact number computed while parsing")
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->group("Limits");
  command
      .add_option("--max-file-bytes", options.max_file_bytes,
                  "Maximum size of one derivation file in bytes")
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->group("Limits");
  command
      .add_option("--max-work", options.work_units, "Work budget for one proof, in term products")
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->group("Limits");
}

}  // namespace dc::cli

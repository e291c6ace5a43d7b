#include "cli/limit_options.hpp"

#include <chrono>
#include <cmath>
#include <cstdint>

namespace dc::cli {

void add_limit_options(CLI::App& command, LimitOptions& options, LimitScope scope) {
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
  if (scope == LimitScope::single_proofs) return;
  command
      .add_option("--max-total-work", options.total_work_units,
                  "Work budget for all proofs of one derivation file, in term products")
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->group("Limits");
  command
      .add_option("--time-limit", options.time_limit_seconds,
                  "Wall-clock seconds for one derivation file (0: none); claims left "
                  "when it passes are UNPROVED, so verdicts then depend on the machine")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e9))
      ->group("Limits");
}

kernel::CheckOptions check_options(const LimitOptions& options) {
  kernel::CheckOptions o;
  o.work_units = options.work_units;
  o.total_work_units = options.total_work_units;
  if (options.time_limit_seconds > 0) {
    o.time_limit = std::chrono::milliseconds(
        static_cast<std::int64_t>(std::ceil(options.time_limit_seconds * 1000)));
  }
  return o;
}

}  // namespace dc::cli

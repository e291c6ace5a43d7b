#pragma once
// Flags that raise the parser's limits and the proof work budget; shared by
// every subcommand that reads expressions.

#include <cstddef>
#include <cstdint>

#include <CLI/CLI.hpp>

#include "expr/limits.hpp"
#include "kernel/check.hpp"
#include "trig/budget.hpp"

namespace dc::cli {

struct LimitOptions {
  expr::Limits limits;
  /// Bytes in one derivation file.
  std::size_t max_file_bytes = std::size_t{4} << 20;
  std::uint64_t work_units = trig::Budget::default_units;
  /// All proofs of one derivation file together.
  std::uint64_t total_work_units = trig::WorkPool::default_units;
  /// Wall-clock seconds for one derivation file; 0 is no limit.
  double time_limit_seconds = 0;
};

/// The kernel's options for these limits.
[[nodiscard]] kernel::CheckOptions check_options(const LimitOptions& options);

/// What a subcommand checks: derivation files (verify, report, explain) get
/// the per-file limits too; prove, matrix and identify decide one statement
/// or one matrix and have only --max-work.
enum class LimitScope { derivation_files, single_proofs };

/// Adds --max-depth, --max-literal-digits, --max-exponent,
/// --max-expression-bytes, --max-number-digits, --max-file-bytes and
/// --max-work to `command`, and for derivation files also --max-total-work
/// and --time-limit.
void add_limit_options(CLI::App& command, LimitOptions& options,
                       LimitScope scope = LimitScope::derivation_files);

}  // namespace dc::cli

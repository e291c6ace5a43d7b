#pragma once
// Reads a derivation file (docs/derivation-format.md) into the untrusted model
// of model.hpp. Every error is positioned in the file; nothing mathematical is
// checked here (that is the kernel's job).

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "derivation/model.hpp"
#include "diag/diagnostic.hpp"
#include "expr/limits.hpp"

namespace dc::derivation {

/// Limits on an untrusted derivation file; hitting one is bad input.
struct LoadLimits {
  /// Bytes in one file (checked before reading it).
  std::size_t max_file_bytes = 4u << 20;  // 4 MiB
  /// Passed to parse_expression for every expression of the file.
  expr::Limits expressions;
  /// Schema errors reported for one file; the rest are summed up in one last line.
  std::size_t max_errors = 100;
};

/// Bad input: one or more positioned diagnostics (all schema errors found, in
/// file order; a TOML syntax error stops at the first). `what()` is their text
/// lines, joined by newlines.
class LoadError : public std::runtime_error {
 public:
  explicit LoadError(std::vector<diag::Diagnostic> diagnostics);
  [[nodiscard]] const std::vector<diag::Diagnostic>& diagnostics() const { return diagnostics_; }
  /// Each diagnostic as its "file:line:col: error: message" line.
  [[nodiscard]] std::vector<std::string> lines() const;

 private:
  std::vector<diag::Diagnostic> diagnostics_;
};

/// Reads and validates the derivation file at `path` (errors name the file by
/// `path` as given). Refuses, with a line "PATH:1:1: error: ...", anything but
/// a readable regular file of at most `limits.max_file_bytes` bytes; never
/// blocks on a FIFO or device. Throws LoadError on any bad input.
[[nodiscard]] Derivation load_file(const std::string& path, const LoadLimits& limits = {});

/// Validates `text` as a derivation file called `name` (used in error lines
/// and as Derivation::file). Throws LoadError on any bad input.
[[nodiscard]] Derivation load_text(std::string_view text, const std::string& name,
                                   const LoadLimits& limits = {});

/// The .toml files of a directory (sorted by name, not recursive; hidden
/// files such as editors' lock files are skipped), as "path/name"; or `path`
/// itself if it is not a directory (load_file then says what is wrong with
/// it). Throws LoadError if the directory cannot be read.
[[nodiscard]] std::vector<std::string> derivation_files(const std::string& path);

}  // namespace dc::derivation

#pragma once
// What `derivcheck verify` hands to its output writers: the checked
// derivations (with their paths as the user gave them), the files that failed
// to load, and the methods compared entry by entry. Writers only print these
// results; every verdict in them was made by the kernel.

#include <cstddef>
#include <string>
#include <vector>

#include "diag/diagnostic.hpp"
#include "kernel/results.hpp"

namespace dc::report {

/// One derivation file that loaded and was checked.
struct CheckedFile {
  std::string path;  ///< as the user gave it, or as derivation_files returned it
  kernel::CheckedDerivation derivation;
};

/// One file (or directory) that could not be loaded: bad input. Each writer
/// words its diagnostics itself, from their fields.
struct LoadFailure {
  std::string path;
  std::vector<diag::Diagnostic> diagnostics;  ///< in file order
};

struct VerificationReport {
  std::vector<CheckedFile> files;  ///< in the order they were given
  std::vector<LoadFailure> load_failures;
  std::vector<kernel::Comparison> comparisons;
  std::string tool_version;  ///< e.g. "0.1.0", for SARIF's tool driver
};

/// The kernel's verdict on the whole report (kernel::overall_verdict): a file
/// that failed to load counts as not checked.
[[nodiscard]] kernel::OverallVerdict overall_verdict(const VerificationReport& report);

/// Counts for the summary line. Claims are setup and step claims; the
/// comparisons are counted apart.
struct Tally {
  std::size_t derivations = 0;
  std::size_t steps = 0;
  std::size_t claims = 0;
  std::size_t proved = 0;
  std::size_t refuted = 0;
  std::size_t unproved = 0;
  std::size_t files_not_loaded = 0;
};

[[nodiscard]] Tally tally(const VerificationReport& report);

/// "summary: 3 derivations, 30 steps, 95 claims: 95 proved, 0 refuted, 0
/// unproved", plus "; 1 file not loaded" when one was not.
[[nodiscard]] std::string summary_line(const VerificationReport& report);

}  // namespace dc::report

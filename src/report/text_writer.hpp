#pragma once
// The terminal format of `derivcheck verify`: one line per derivation and
// per step, the failing claims with their positions, the comparison of the
// methods, and a summary line.

#include <iosfwd>
#include <vector>

#include "diag/diagnostic.hpp"
#include "report/verification_report.hpp"

namespace dc::report {

struct TextOptions {
  /// List every claim under every step (and every setup claim and
  /// comparison), not only the failing ones.
  bool all_claims = false;
};

/// Writes `report` as text. Load errors are not repeated here: the command
/// prints them on stderr.
void write_text(std::ostream& out, const VerificationReport& report,
                const TextOptions& options = {});

/// Writes each diagnostic as its text lines ("FILE:LINE:COL: error: ...", then
/// its notes): how the commands print bad input on stderr.
void write_diagnostics(std::ostream& out, const std::vector<diag::Diagnostic>& diagnostics);

}  // namespace dc::report

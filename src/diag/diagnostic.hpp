#pragma once
// One problem found in an input (a derivation file, an identity, a table),
// made where it is found and worded into text, JSON, JUnit, SARIF or GitHub
// annotations only at the output (docs/architecture.md, "Diagnostics").

#include <optional>
#include <string>
#include <vector>

#include "expr/source_position.hpp"

namespace dc::diag {

enum class Severity { error, warning, note };

/// A further remark on a diagnostic, at its own place if it has one.
struct Note {
  std::optional<expr::SourcePosition> position;
  std::string message;
  friend bool operator==(const Note&, const Note&) = default;
};

struct Diagnostic {
  std::string file;               ///< as the user named it
  expr::SourcePosition position;  ///< 1-based line and column (code points)
  Severity severity = Severity::error;
  std::string message;  ///< one line, no position, no "error: "
  std::vector<Note> notes;
  friend bool operator==(const Diagnostic&, const Diagnostic&) = default;
};

/// An error at `position` of `file`, without notes.
[[nodiscard]] Diagnostic error(std::string file, expr::SourcePosition position,
                               std::string message);

/// The error of a source text called `file` (an expression the user typed,
/// "<lhs>") where `source_error` puts it, with its message.
[[nodiscard]] Diagnostic error(std::string file, const expr::SourceError& source_error);

/// "error", "warning" or "note".
[[nodiscard]] const char* severity_name(Severity severity);

/// "FILE:LINE:COL: SEVERITY: MESSAGE", the error line of the command-line
/// contract, followed by one "FILE:LINE:COL: note: ..." line per note.
[[nodiscard]] std::vector<std::string> text_lines(const Diagnostic& diagnostic);

/// The first line of text_lines: the diagnostic without its notes.
[[nodiscard]] std::string text_line(const Diagnostic& diagnostic);

}  // namespace dc::diag

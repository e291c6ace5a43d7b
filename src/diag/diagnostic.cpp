#include "diag/diagnostic.hpp"

namespace dc::diag {
namespace {

std::string located(const std::string& file, expr::SourcePosition position) {
  return file + ":" + std::to_string(position.line) + ":" + std::to_string(position.column);
}

}  // namespace

const char* severity_name(Severity severity) {
  switch (severity) {
    case Severity::error:
      return "error";
    case Severity::warning:
      return "warning";
    case Severity::note:
      return "note";
  }
  return "error";
}

std::string text_line(const Diagnostic& diagnostic) {
  return located(diagnostic.file, diagnostic.position) + ": " + severity_name(diagnostic.severity) +
         ": " + diagnostic.message;
}

std::vector<std::string> text_lines(const Diagnostic& diagnostic) {
  std::vector<std::string> lines{text_line(diagnostic)};
  for (const Note& note : diagnostic.notes) {
    lines.push_back(located(diagnostic.file, note.position.value_or(diagnostic.position)) +
                    ": note: " + note.message);
  }
  return lines;
}

}  // namespace dc::diag

#include "diag/diagnostic.hpp"

#include <utility>

namespace dc::diag {
namespace {

std::string located(const std::string& file, expr::SourcePosition position) {
  return file + ":" + std::to_string(position.line) + ":" + std::to_string(position.column);
}

}  // namespace

Diagnostic error(std::string file, expr::SourcePosition position, std::string message) {
  Diagnostic diagnostic;
  diagnostic.file = std::move(file);
  diagnostic.position = position;
  diagnostic.message = std::move(message);
  return diagnostic;
}

Diagnostic error(std::string file, const expr::SourceError& source_error) {
  return diag::error(std::move(file), source_error.position(), source_error.what());
}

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

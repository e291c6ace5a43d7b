#pragma once
// Positions in a source text and errors that carry one.

#include <cstddef>
#include <stdexcept>
#include <string>

namespace dc::expr {

/// A 1-based line and column. Columns count Unicode code points, not bytes,
/// so a position matches what an editor shows on a line holding "ω" or "°".
struct SourcePosition {
  std::size_t line = 1;
  std::size_t column = 1;
  friend bool operator==(const SourcePosition&, const SourcePosition&) = default;
};

/// Bad input at a known place: a syntax error, an unknown name, a limit hit.
/// `what()` is the bare message; `position()` says where.
class SourceError : public std::runtime_error {
 public:
  SourceError(SourcePosition position, const std::string& message)
      : std::runtime_error(message), position_(position) {}
  [[nodiscard]] SourcePosition position() const { return position_; }

 private:
  SourcePosition position_;
};

/// Formats "NAME:LINE:COL: error: MESSAGE", the one error line format of the
/// command-line contract (docs/architecture.md, "The command-line contract").
std::string format_error(const std::string& source_name, const SourceError& error);

}  // namespace dc::expr

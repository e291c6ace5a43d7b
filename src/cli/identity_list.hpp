#pragma once
// The file `prove --file` reads: one identity `lhs = rhs` a line, `#` to the
// end of a line a comment, blank lines skipped. Only splits the lines; the
// sides are parsed by expr::parse_written at the positions given here.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "diag/diagnostic.hpp"
#include "expr/source_position.hpp"

namespace dc::cli {

struct IdentityLine {
  std::size_t line = 0;  ///< 1-based
  std::string lhs;       ///< as written, without surrounding blanks
  std::string rhs;
  expr::SourcePosition lhs_at;  ///< where lhs (as kept here) starts in the file
  expr::SourcePosition rhs_at;
};

struct IdentityList {
  std::vector<IdentityLine> identities;    ///< in file order
  std::vector<diag::Diagnostic> problems;  ///< lines that are not `lhs = rhs`, in file order
};

/// Splits `text` (the contents of `file`) into its identities. A line with
/// no '=', more than one, or an empty side is a problem at its column
/// (code points, 1-based), and the other lines are still read.
[[nodiscard]] IdentityList split_identity_list(std::string_view text, const std::string& file);

}  // namespace dc::cli

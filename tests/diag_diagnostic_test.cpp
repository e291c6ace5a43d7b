// diag::Diagnostic: made from its fields (or an expression's SourceError) and
// worded as the command line's "FILE:LINE:COL: SEVERITY: MESSAGE" lines.

#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "diag/diagnostic.hpp"
#include "expr/source_position.hpp"

namespace dc::test {
namespace {

TEST(DiagDiagnostic, ErrorHasItsFieldsAndNoNotes) {
  const diag::Diagnostic d = diag::error("a.toml", {3, 7}, "unknown rule 'sine'");
  EXPECT_EQ(d.file, "a.toml");
  EXPECT_EQ(d.position, (expr::SourcePosition{3, 7}));
  EXPECT_EQ(d.severity, diag::Severity::error);
  EXPECT_EQ(d.message, "unknown rule 'sine'");
  EXPECT_TRUE(d.notes.empty());
}

TEST(DiagDiagnostic, FromASourceErrorTakesItsPositionAndMessage) {
  const expr::SourceError error({1, 5}, "expected an expression");
  const diag::Diagnostic d = diag::error("<lhs>", error);
  EXPECT_EQ(d, diag::error("<lhs>", {1, 5}, "expected an expression"));
  EXPECT_EQ(diag::text_line(d), "<lhs>:1:5: error: expected an expression");
}

TEST(DiagDiagnostic, TextLineIsTheCommandLineErrorLine) {
  EXPECT_EQ(diag::text_line(diag::error("dir/a.toml", {12, 5}, "x")), "dir/a.toml:12:5: error: x");
  diag::Diagnostic w = diag::error("a.toml", {1, 1}, "y");
  w.severity = diag::Severity::warning;
  EXPECT_EQ(diag::text_line(w), "a.toml:1:1: warning: y");
}

// The fields are kept as they are: a path or message that looks like an
// error line of its own is not taken apart or escaped.
TEST(DiagDiagnostic, TextLineKeepsColonsInPathAndMessage) {
  const diag::Diagnostic d =
      diag::error("dir/x:1:2: error: y.toml", {12, 5}, "expected ':', got 1:2: error: x");
  EXPECT_EQ(diag::text_line(d),
            "dir/x:1:2: error: y.toml:12:5: error: expected ':', got 1:2: error: x");
}

TEST(DiagDiagnostic, TextLinesAddOneLinePerNoteAtItsPlaceOrTheDiagnostics) {
  diag::Diagnostic d = diag::error("a.toml", {3, 7}, "unknown rule 'sine'");
  d.notes.push_back({expr::SourcePosition{1, 2}, "rules are listed here"});
  d.notes.push_back({std::nullopt, "did you mean 'sine-rule'?"});
  EXPECT_EQ(diag::text_lines(d),
            (std::vector<std::string>{"a.toml:3:7: error: unknown rule 'sine'",
                                      "a.toml:1:2: note: rules are listed here",
                                      "a.toml:3:7: note: did you mean 'sine-rule'?"}));
  EXPECT_EQ(diag::text_line(d), "a.toml:3:7: error: unknown rule 'sine'");
}

TEST(DiagDiagnostic, SeverityNames) {
  EXPECT_STREQ(diag::severity_name(diag::Severity::error), "error");
  EXPECT_STREQ(diag::severity_name(diag::Severity::warning), "warning");
  EXPECT_STREQ(diag::severity_name(diag::Severity::note), "note");
}

}  // namespace
}  // namespace dc::test

// Tests of derivation/matrix_table: the JSON table identify reads, with its
// problems as positioned diagnostics in file order.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "derivation/loader.hpp"
#include "derivation/matrix_table.hpp"
#include "diag/diagnostic.hpp"
#include "expr/printer.hpp"

namespace dc::derivation {
namespace {

std::vector<diag::Diagnostic> diagnostics_of(const std::string& text) {
  try {
    (void)read_matrix_table(text, "t.json", LoadLimits{});
  } catch (const LoadError& e) {
    return e.diagnostics();
  }
  ADD_FAILURE() << "no LoadError for " << text;
  return {};
}

TEST(MatrixTable, ReadsAnglesAndEntriesWithGreekNames) {
  const MatrixTable t = read_matrix_table(
      R"json({"angles": ["ω", "b", "c"], "sequence": "xyz",
              "matrix": [["cos(omega)", "0", "b"], ["1", "2", "3"], ["c", "b*c", "-1"]]})json",
      "t.json", LoadLimits{});
  EXPECT_EQ(t.names[0], "omega");
  EXPECT_EQ(t.names[2], "c");
  EXPECT_EQ(expr::print(t.matrix[0][0], t.symbols), "cos(omega)");
  EXPECT_EQ(expr::print(t.matrix[2][1], t.symbols), "b*c");
  EXPECT_TRUE(t.matrix[0][2].is_equal(t.angles[1]));
}

TEST(MatrixTable, SchemaProblemsAreDiagnosticsInFileOrder) {
  const auto d = diagnostics_of(
      R"json({"matrx": 1, "angles": ["a", "sin", "a"], "matrix": [["a","a","a"],["a","a","a"],[1]]})json");
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0].file, "t.json");
  EXPECT_EQ(d[0].severity, diag::Severity::error);
  EXPECT_EQ(d[0].position.line, 1);
  EXPECT_EQ(d[0].position.column, 2);
  EXPECT_EQ(d[0].message.rfind("unknown key 'matrx'", 0), 0u);
  EXPECT_EQ(d[1].message, "'sin' is reserved in the expression syntax and cannot name an angle");
  EXPECT_EQ(d[1].position.column, 30);
  EXPECT_EQ(d[2].message, "angle 'a' is named twice");
  EXPECT_EQ(d[3].message, "row 3 must be an array of three strings (expressions)");
  EXPECT_EQ(diag::text_line(d[2]), "t.json:1:37: error: angle 'a' is named twice");
}

TEST(MatrixTable, InvalidJsonAndBadEntriesArePositioned) {
  const auto syntax = diagnostics_of("{\n  \"angles\": [,]}");
  ASSERT_EQ(syntax.size(), 1u);
  EXPECT_EQ(syntax[0].position.line, 2);
  EXPECT_EQ(syntax[0].message.rfind("invalid JSON: ", 0), 0u);
  const auto entry = diagnostics_of(
      R"json({"angles": ["a", "b", "c"], "matrix": [["a","x","a"],["a","a","a"],["a","a","a"]]})json");
  ASSERT_EQ(entry.size(), 1u);
  EXPECT_EQ(entry[0].message.rfind("a12: unknown symbol 'x'", 0), 0u);
  EXPECT_EQ(entry[0].position.column, 46);  // the x inside its string
}

TEST(MatrixTable, ARegularFileOnly) {
  try {
    (void)load_matrix_table("/", LoadLimits{});
    FAIL() << "a directory was read";
  } catch (const LoadError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(diag::text_line(e.diagnostics()[0]),
              "/:1:1: error: this is a directory, not a JSON file");
  }
}

TEST(ExpressionAngleName, GreekLettersByNameAndNoReservedWords) {
  EXPECT_EQ(expression_angle_name("φ"), "phi");
  EXPECT_EQ(expression_angle_name("t_1"), "t_1");
  EXPECT_THROW((void)expression_angle_name("cos"), std::invalid_argument);
  EXPECT_THROW((void)expression_angle_name("1t"), std::invalid_argument);
  EXPECT_THROW((void)expression_angle_name(""), std::invalid_argument);
}

}  // namespace
}  // namespace dc::derivation

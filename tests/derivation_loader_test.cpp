// The loader's entry: the dispatch by method (its keys, an unknown method),
// LoadError, and the must-fail corpus, each file giving its exact error line.

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "derivation/loader.hpp"
#include "support/derivation_loading.hpp"
#include "support/test_support.hpp"

namespace dc::derivation {
namespace {

using namespace loader_test;
using ::testing::ElementsAre;

TEST(DerivationLoader, ToStringNamesEachMethod) {
  EXPECT_STREQ(to_string(Method::spherical), "spherical");
  EXPECT_STREQ(to_string(Method::substitution), "substitution");
  EXPECT_STREQ(to_string(Method::matrix_product), "matrix-product");
}

TEST(DerivationLoader, UnknownTopLevelKeysNameTheMethodsKeys) {
  const std::string text = replaced(spherical_file, "note = \"a note\"", "colour = 1");
  EXPECT_EQ(error_of(text),
            err("5:1",
                "unknown key 'colour' at the top level of a spherical derivation; "
                "expected one of: format, title, source, method, note, reference, angles, "
                "axes, points, steps, derives"));
}

TEST(DerivationLoader, MethodMustBeKnown) {
  EXPECT_EQ(error_of(replaced(spherical_file, "method = \"spherical\"", "method = \"algebra\"")),
            err("4:10",
                "unknown method 'algebra' (methods: spherical, substitution, "
                "matrix-product)"));
}

TEST(DerivationLoader, LoadErrorWhatJoinsTheLines) {
  const LoadError error({{"a", {1, 1}, dc::diag::Severity::error, "x", {}},
                         {"a", {2, 1}, dc::diag::Severity::error, "y", {}}});
  EXPECT_STREQ(error.what(), "a:1:1: error: x\na:2:1: error: y");
  EXPECT_THAT(error.lines(), ElementsAre("a:1:1: error: x", "a:2:1: error: y"));
}

struct CorpusCase {
  const char* file;
  const char* expected;  // the error line, the path relative to the source tree
};

class FailCorpus : public ::testing::TestWithParam<CorpusCase> {};

TEST_P(FailCorpus, GivesTheExactErrorLine) {
  const std::string relative = std::string("tests/corpus/fail/") + GetParam().file;
  const std::string path = test::source_path(relative);
  const std::string expected = GetParam().expected;
  ASSERT_TRUE(expected.starts_with(relative + ":"));
  EXPECT_THAT(file_errors_of(path), ElementsAre(path + expected.substr(relative.size())));
  // The file's comment states the same line.
  std::ifstream in(path);
  std::string defect;
  std::string expectation;
  std::getline(in, defect);
  std::getline(in, expectation);
  EXPECT_TRUE(defect.starts_with("# Defect: ")) << defect;
  EXPECT_EQ(expectation, "# Expected: " + expected);
}

INSTANTIATE_TEST_SUITE_P(
    DerivationLoader, FailCorpus,
    ::testing::Values(
        CorpusCase{"duplicate-key.toml",
                   "tests/corpus/fail/duplicate-key.toml:32:1: error: duplicate key 'rule' "
                   "(already defined as a string)"},
        CorpusCase{"unknown-key.toml",
                   "tests/corpus/fail/unknown-key.toml:28:1: error: unknown key 'colour' in "
                   "[[steps]]; expected one of: id, equation, figure, target, arc, triangle, "
                   "transcribed, rule, instance, result, text, claims"},
        CorpusCase{"missing-field.toml",
                   "tests/corpus/fail/missing-field.toml:24:1: error: step 'a12' has no 'rule'"},
        CorpusCase{"unknown-point.toml",
                   "tests/corpus/fail/unknown-point.toml:30:24: error: unknown point 'q' "
                   "(points: x*, y*, z*, x, y, z)"},
        CorpusCase{"unknown-rule.toml",
                   "tests/corpus/fail/unknown-rule.toml:31:8: error: unknown rule "
                   "'law-of-tangents' (rules: right-triangle, law-of-cosines, arc-sum, "
                   "arc-difference)"},
        CorpusCase{"unknown-symbol.toml",
                   "tests/corpus/fail/unknown-symbol.toml:33:15: error: unknown symbol 'theta' "
                   "(declared: phi)"},
        CorpusCase{"wrong-type.toml",
                   "tests/corpus/fail/wrong-type.toml:27:10: error: 'figure' must be an "
                   "integer, not a string"},
        CorpusCase{"bad-expression.toml",
                   "tests/corpus/fail/bad-expression.toml:32:17: error: expected an expression, "
                   "found ')'"},
        CorpusCase{"basic-string-expression.toml",
                   "tests/corpus/fail/basic-string-expression.toml:33:10: error: 'result' is a "
                   "\"double-quoted\" string; write expressions in literal strings ('...') so "
                   "positions inside them are exact"},
        CorpusCase{"point-defined-later.toml",
                   "tests/corpus/fail/point-defined-later.toml:20:32: error: point 'y' is used "
                   "before it is defined (points may only refer to points above them)"}),
    [](const auto& corpus_case) {
      std::string name = corpus_case.param.file;
      name = name.substr(0, name.find('.'));
      std::replace(name.begin(), name.end(), '-', '_');
      return name;
    });

}  // namespace
}  // namespace dc::derivation

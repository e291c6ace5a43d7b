// The loader's entry: the dispatch by method (its keys, an unknown method) and
// LoadError. The must-fail corpus's load errors: tests/corpus_must_fail_test.cpp.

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
                "axes, points, triangle, steps, derives"));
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

}  // namespace
}  // namespace dc::derivation

// Source positions and the one error line format "NAME:LINE:COL: error: MESSAGE".

#include <exception>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "expr/source_position.hpp"

namespace dc::expr {
namespace {

TEST(ExprSourcePosition, StartsAtLineOneColumnOne) {
  const SourcePosition p;
  EXPECT_EQ(p.line, 1u);
  EXPECT_EQ(p.column, 1u);
  EXPECT_EQ(p, (SourcePosition{1, 1}));
  EXPECT_FALSE((SourcePosition{1, 2}) == (SourcePosition{2, 1}));
  EXPECT_FALSE((SourcePosition{3, 4}) == (SourcePosition{3, 5}));
}

TEST(ExprSourcePosition, ErrorCarriesItsBareMessageAndPosition) {
  const SourceError error({12, 7}, "unknown symbol 'q'");
  EXPECT_STREQ(error.what(), "unknown symbol 'q'");
  EXPECT_EQ(error.position(), (SourcePosition{12, 7}));
  // Callers that catch std::runtime_error still get the message.
  try {
    throw SourceError({2, 3}, "division by zero");
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "division by zero");
  }
}

TEST(ExprSourcePosition, ACopyOrARethrowKeepsThePosition) {
  // Errors cross layers by copy (exception_ptr, results): nothing may be lost.
  std::exception_ptr caught;
  try {
    throw SourceError({40000, 123}, "nested deeper than 256 levels");
  } catch (...) {
    caught = std::current_exception();
  }
  try {
    std::rethrow_exception(caught);
  } catch (const SourceError& e) {
    const SourceError copy = e;
    EXPECT_EQ(copy.position(), (SourcePosition{40000, 123}));
    EXPECT_STREQ(copy.what(), "nested deeper than 256 levels");
  }
}

TEST(ExprSourcePosition, FormatsTheOneErrorLine) {
  EXPECT_EQ(format_error("paper.toml", SourceError({12, 7}, "unknown symbol 'q'")),
            "paper.toml:12:7: error: unknown symbol 'q'");
  EXPECT_EQ(format_error("<stdin>", SourceError({1, 1}, "x")), "<stdin>:1:1: error: x");
  EXPECT_EQ(format_error("", SourceError({100000, 2}, "")), ":100000:2: error: ");
}

}  // namespace
}  // namespace dc::expr

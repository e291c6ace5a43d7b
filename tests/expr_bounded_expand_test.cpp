// The limit on GiNaC's expand(): the bound is exact for powers and products
// of sums, never below the real number of terms, and a power of a sum that
// GiNaC would spend hours or all memory on is refused at once.

#include <random>
#include <string>

#include <gtest/gtest.h>

#include "expr/bounded_expand.hpp"
#include "expr/parser.hpp"

namespace dc::expr {
namespace {

class ExprBoundedExpand : public ::testing::Test {
 protected:
  GiNaC::ex parse(const std::string& text) { return parse_expression(text, symbols); }
  static double terms(const GiNaC::ex& e) {
    const GiNaC::ex expanded = e.expand();
    return GiNaC::is_a<GiNaC::add>(expanded) ? static_cast<double>(expanded.nops()) : 1;
  }
  SymbolTable symbols;
};

TEST_F(ExprBoundedExpand, BoundIsExactForPowersAndProductsOfSums) {
  for (const char* text : {"(x + y)^3", "(x + y + z)^2", "(x + y)*(z + w)", "(x + y + z + w)^5",
                           "x*y*z", "x + y + z"}) {
    const GiNaC::ex e = parse(text);
    EXPECT_EQ(expanded_terms_bound(e), terms(e)) << text;
  }
  // A negative power counts as the positive one: more than GiNaC 1.8 does
  // (it keeps (x + y)^-4), safe should a later one expand it.
  EXPECT_EQ(expanded_terms_bound(parse("(x + y)^-4")), 5);
  // Function arguments are not expanded by GiNaC.
  EXPECT_EQ(expanded_terms_bound(parse("sin((x + y)^500)")), 1);
}

TEST_F(ExprBoundedExpand, BoundIsNeverBelowTheTermsGiNaCMakes) {
  std::mt19937 random(20261217);
  const char* atoms[] = {"x", "y", "z", "sin(x)", "cos(y)", "2", "(x - y)", "(y + z + 1)"};
  for (int round = 0; round < 300; ++round) {
    std::string text = atoms[random() % 8];
    for (int k = 0; k < 4; ++k) {
      const std::string other = atoms[random() % 8];
      switch (random() % 3) {
        case 0:
          text = "(" + text + " + " + other + ")";
          break;
        case 1:
          text = "(" + text + ")*" + other;
          break;
        default:
          text = "(" + text + ")^" + std::to_string(random() % 4 + 1);
          break;
      }
    }
    const GiNaC::ex e = parse(text);
    EXPECT_GE(expanded_terms_bound(e), terms(e)) << text;
  }
}

TEST_F(ExprBoundedExpand, AtUnderAndOverTheLimit) {
  // (x + y)^n has n + 1 terms.
  EXPECT_TRUE(bounded_expand(parse("(x + y)^98"), 100));
  const auto at = bounded_expand(parse("(x + y)^99"), 100);
  ASSERT_TRUE(at);
  EXPECT_EQ(at->nops(), 100U);
  EXPECT_FALSE(bounded_expand(parse("(x + y)^100"), 100));
}

TEST_F(ExprBoundedExpand, APowerOfASumGiNaCCannotExpandIsRefusedAtOnce) {
  // C(3004, 4), about 3.4 * 10^12 terms; GiNaC itself throws std::bad_alloc
  // or runs for hours.
  const GiNaC::ex e = parse("(sin(x) + cos(x) + sin(y) + cos(y) + sin(z))^3000");
  EXPECT_EQ(expanded_terms_bound(e), 3004.0 * 3003 * 3002 * 3001 / 24);
  EXPECT_FALSE(bounded_expand(e));
  EXPECT_TRUE(expand_or_keep(e).is_equal(e));
  // Saturates, never overflows to infinity or NaN.
  const double huge = expanded_terms_bound(parse("((x + y + z)^10000 + w)^10000"));
  EXPECT_GT(huge, 1e299);
  EXPECT_LE(huge, 1e300);
}

}  // namespace
}  // namespace dc::expr

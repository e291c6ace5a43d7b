// The counterexample search: a point it finds really separates the sides,
// checked exactly here (multiples of 15 degrees through the exact constants,
// rational points of the circle through rationals), and respects every
// nonzero, nonnegative and positive condition; it gives up rather than
// return a point that breaks one.

#include <optional>
#include <string>

#include <cln/integer.h>
#include <gtest/gtest.h>

#include "trig/counterexample.hpp"
#include "trig/exact_constants.hpp"

namespace dc::trig::detail {
namespace {

using GiNaC::ex;

const GiNaC::symbol x("x");
// sin(x)^2 = 1 - cos(x) is false; its difference is cos(x) - cos(x)^2 once
// sin^2 is reduced.
const ex lhs = GiNaC::pow(GiNaC::sin(x), 2);
const ex rhs = 1 - GiNaC::cos(x);

struct Polys {
  Polys() {
    basis.scan(lhs - rhs);
    const PolyRing ring = basis.ring();
    Budget budget;
    cos_x = TrigPoly::cos_of(ring, 0);
    sin_x = TrigPoly::sin_of(ring, 0);
    difference = cos_x;
    difference -= multiply(cos_x, cos_x, budget);
    minus_cos_x = -cos_x;
    sin_12x = power(ComplexTrigPoly{cos_x, sin_x}, 12, budget).im;
  }
  AngleBasis basis;
  TrigPoly cos_x{PolyRing{}}, sin_x{PolyRing{}}, difference{PolyRing{}}, minus_cos_x{PolyRing{}},
      sin_12x{PolyRing{}};
};

// The point's angle as j * 15 degrees; fails the test if it is not one.
long twelfths_of(const AngleValue& angle) {
  EXPECT_TRUE(angle.exact_degrees);
  const long degrees = std::stol(angle.degrees);
  EXPECT_EQ(std::to_string(degrees), angle.degrees);
  EXPECT_EQ(degrees % 15, 0);
  return degrees / 15;
}

// p at x = j * 15 degrees, exactly.
Surd at_twelfths(const TrigPoly& p, long j) {
  const Surd c = cos_pi_twelfths(j), s = sin_pi_twelfths(j);
  Surd total;
  for (const auto& [m, coefficient] : p.terms()) {
    Surd term = coefficient;
    for (std::uint32_t k = 0; k < (m[0] >> 1); ++k) term = term * c;
    if (m[0] & 1u) term = term * s;
    total += term;
  }
  return total;
}

long mod24(long j) { return ((j % 24) + 24) % 24; }

TEST(TrigCounterexample, APointSeparatesTheSidesExactly) {
  Polys s;
  Budget budget;
  const auto found =
      find_exact_counterexample(s.basis, {{&s.difference}, {}, {}}, lhs, rhs, {}, budget);
  ASSERT_TRUE(found.has_value());
  EXPECT_TRUE(found->exact);
  ASSERT_EQ(found->angles.size(), 1u);
  EXPECT_EQ(found->angles[0].name, "x");
  const long j = twelfths_of(found->angles[0]);
  const Surd left = sin_pi_twelfths(j) * sin_pi_twelfths(j);
  const Surd right = Surd(1) - cos_pi_twelfths(j);
  EXPECT_FALSE(left == right);
  EXPECT_FALSE(at_twelfths(s.difference, j).is_zero());
  EXPECT_NE(found->left_value, found->right_value);
  EXPECT_GT(budget.spent(), 0u);  // the search is charged
}

TEST(TrigCounterexample, ThePointMeetsEveryCondition) {
  Polys s;
  Budget budget;
  // sin(x) > 0 and cos(x) <= 0 (and the sides differ): 90 < x < 180 degrees.
  const PointConditions conditions{{&s.difference, &s.sin_x}, {&s.minus_cos_x}, {&s.sin_x}};
  const auto found = find_exact_counterexample(s.basis, conditions, lhs, rhs, {}, budget);
  ASSERT_TRUE(found.has_value());
  const long j = mod24(twelfths_of(found->angles.at(0)));
  EXPECT_TRUE(j > 6 && j < 12) << j;
  EXPECT_FALSE(at_twelfths(s.difference, j).is_zero());
}

TEST(TrigCounterexample, APointInsideTheDomainIsPreferred) {
  Polys s;
  Budget budget;
  const DegreeDomain domain{{"x", {GiNaC::numeric(200), GiNaC::numeric(260)}}};
  const auto found =
      find_exact_counterexample(s.basis, {{&s.difference}, {}, {}}, lhs, rhs, domain, budget);
  ASSERT_TRUE(found.has_value());
  const long degrees = 15 * twelfths_of(found->angles.at(0));
  EXPECT_TRUE(degrees > 200 && degrees < 260) << degrees;
}

TEST(TrigCounterexample, RationalPointsOfTheCircleWhenNoMultipleOf15Will) {
  Polys s;
  Budget budget;
  // sin(12x) vanishes at every multiple of 15 degrees.
  const auto found = find_exact_counterexample(s.basis, {{&s.difference, &s.sin_12x}, {}, {}}, lhs,
                                               rhs, {}, budget);
  ASSERT_TRUE(found.has_value());
  EXPECT_TRUE(found->exact);
  const AngleValue& angle = found->angles.at(0);
  EXPECT_FALSE(angle.exact_degrees);
  // x = 2*atan(t): cos x and sin x are rational, so check the conditions exactly.
  ASSERT_EQ(angle.exact_value.rfind("2*atan(", 0), 0u) << angle.exact_value;
  const std::string t_text = angle.exact_value.substr(7, angle.exact_value.size() - 8);
  const cln::cl_RA t = cln::cl_RA(t_text.c_str());
  const cln::cl_RA c = (1 - t * t) / (1 + t * t), sn = 2 * t / (1 + t * t);
  EXPECT_NE(c, c * c);  // the difference cos x - cos^2 x
  cln::cl_RA sin_12 = 0;
  for (const auto& [m, coefficient] : s.sin_12x.terms()) {
    ASSERT_TRUE(coefficient.is_rational());
    sin_12 = sin_12 + coefficient.rational_part() * cln::expt(c, static_cast<int>(m[0] >> 1)) *
                          ((m[0] & 1u) ? sn : 1);
  }
  EXPECT_NE(sin_12, 0);
}

TEST(TrigCounterexample, NoPointWhenTheConditionsCannotAllHold) {
  Polys s;
  Budget budget;
  const TrigPoly zero(s.basis.ring());
  EXPECT_FALSE(
      find_exact_counterexample(s.basis, {{&zero}, {}, {}}, lhs, rhs, {}, budget).has_value());
  // cos(x) > 0 and -cos(x) > 0 nowhere.
  const PointConditions contradictory{{}, {}, {&s.cos_x, &s.minus_cos_x}};
  EXPECT_FALSE(find_exact_counterexample(s.basis, contradictory, lhs, rhs, {}, budget));
  EXPECT_FALSE(find_defined_point(s.basis, contradictory, {}, budget).has_value());
  Budget tiny(1);
  EXPECT_THROW(
      (void)find_exact_counterexample(s.basis, {{&s.difference}, {}, {}}, lhs, rhs, {}, tiny),
      BudgetExceeded);
}

TEST(TrigCounterexample, ADefinedPointMeetsItsConditions) {
  Polys s;
  Budget budget;
  // sqrt(-cos x) and 1/sin(x) defined, and sin(x) < 0: 180 < x <= 270 degrees.
  const TrigPoly minus_sin = -s.sin_x;
  const auto point =
      find_defined_point(s.basis, {{&s.sin_x}, {&s.minus_cos_x}, {&minus_sin}}, {}, budget);
  ASSERT_TRUE(point.has_value());
  ASSERT_EQ(point->size(), 1u);
  const long j = mod24(twelfths_of(point->at(0)));
  EXPECT_TRUE(j > 12 && j <= 18) << j;
}

TEST(TrigCounterexample, NumericSearchOnlyWhereTheSidesAreDefined) {
  Budget budget;
  // A divisor sin(x) and a radicand cos(x): the first circle point, 2*atan(1/2),
  // has cos = 3/5 and sin = 4/5, so both sides are defined there.
  const auto found =
      find_numeric_counterexample(lhs, rhs, {}, {GiNaC::sin(x)}, {GiNaC::cos(x)}, budget);
  ASSERT_TRUE(found.has_value());
  EXPECT_FALSE(found->exact);
  EXPECT_EQ(found->angles.at(0).exact_value, "2*atan(1/2)");
  EXPECT_EQ(found->left_value, "0.64000000000000000000000000000000000000000000000000");   // 16/25
  EXPECT_EQ(found->right_value, "0.40000000000000000000000000000000000000000000000000");  // 2/5
  // Equal sides are never shown to differ.
  EXPECT_FALSE(
      find_numeric_counterexample(lhs, 1 - GiNaC::pow(GiNaC::cos(x), 2), {}, {}, {}, budget));
}

TEST(TrigCounterexample, SignificantDigits) {
  EXPECT_EQ(format_significant(GiNaC::numeric(3, 4), 20), "0.75000000000000000000");
  EXPECT_EQ(format_significant(GiNaC::numeric(-5, 4) / GiNaC::numeric(10).power(31), 20),
            "-1.2500000000000000000e-31");
  EXPECT_EQ(format_significant(GiNaC::numeric(0), 50), "0");
  EXPECT_EQ(format_significant(GiNaC::numeric(2, 3), 5), "0.66667");
  EXPECT_EQ(format_significant(GiNaC::numeric(123456, 1000), 5), "123.46");
  EXPECT_EQ(format_significant(GiNaC::numeric(99996, 10000), 4), "10.00");
  EXPECT_EQ(format_significant(GiNaC::numeric(123456), 3), "1.23e5");
  EXPECT_EQ(format_significant(GiNaC::numeric(1, 300000), 3), "3.33e-6");
}

}  // namespace
}  // namespace dc::trig::detail

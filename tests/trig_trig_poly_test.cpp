// Trig polynomials: kept reduced by sin(u)^2 + cos(u)^2 - 1, so equal values
// have one form; ring laws on random polynomials; evaluation at rational
// points of the unit circle is a ring homomorphism; work is charged first.

#include <utility>
#include <vector>

#include <cln/integer.h>
#include <gtest/gtest.h>

#include "support/test_support.hpp"
#include "trig/trig_poly.hpp"

namespace dc::trig {
namespace {

using test::Random;
using test::uniform;

const PolyRing ring{2, 1};  // angles u0, u1 and one free variable
TrigPoly c(std::size_t a) { return TrigPoly::cos_of(ring, a); }
TrigPoly s(std::size_t a) { return TrigPoly::sin_of(ring, a); }
TrigPoly k(long n) { return TrigPoly::constant(ring, Surd(n)); }

TrigPoly times(const TrigPoly& a, const TrigPoly& b) {
  Budget budget;
  return multiply(a, b, budget);
}
TrigPoly plus(TrigPoly a, const TrigPoly& b) { return a += b; }
TrigPoly minus(TrigPoly a, const TrigPoly& b) { return a -= b; }

TrigPoly random_poly(Random& random) {
  const Surd sqrt2 = Surd::square_root(2);
  TrigPoly p(ring);
  for (int term = uniform(random, 0, 6); term > 0; --term) {
    Monomial m(ring.slots());
    for (std::size_t a = 0; a < ring.angles; ++a)
      m[a] = static_cast<std::uint32_t>(uniform(random, 0, 3) << 1 | uniform(random, 0, 1));
    m[ring.angles] = static_cast<std::uint32_t>(uniform(random, 0, 2));
    p.add_term(m, Surd(uniform(random, -3, 3)) + Surd(uniform(random, -2, 2)) * sqrt2);
  }
  return p;
}

// The exact value where angle a has cos = (1 - t^2)/(1 + t^2), sin = 2t/(1 + t^2)
// and the free variable is `free`: an evaluation independent of the reduction.
Surd value_at(const TrigPoly& p, const std::vector<cln::cl_RA>& ts, const cln::cl_RA& free) {
  Surd total;
  for (const auto& [m, coefficient] : p.terms()) {
    cln::cl_RA factor = 1;
    for (std::size_t a = 0; a < ring.angles; ++a) {
      const cln::cl_RA t2 = ts[a] * ts[a];
      factor = factor * cln::expt(cln::cl_RA((1 - t2) / (1 + t2)), static_cast<int>(m[a] >> 1));
      if (m[a] & 1u) factor = factor * (2 * ts[a] / (1 + t2));
    }
    factor = factor * cln::expt(free, static_cast<int>(m[ring.angles]));
    total += coefficient * Surd(factor);
  }
  return total;
}

TEST(TrigTrigPoly, PythagorasReducesAway) {
  EXPECT_TRUE(plus(times(s(0), s(0)), times(c(0), c(0))) == k(1));
  EXPECT_TRUE(times(s(1), s(1)) == minus(k(1), times(c(1), c(1))));
  // sin^5 = sin (1 - cos^2)^2: every monomial keeps sin to the power 0 or 1.
  const TrigPoly sin5 = times(times(s(0), s(0)), times(times(s(0), s(0)), s(0)));
  const TrigPoly one_minus_c2 = minus(k(1), times(c(0), c(0)));
  EXPECT_TRUE(sin5 == times(s(0), times(one_minus_c2, one_minus_c2)));
  for (const auto& [m, coefficient] : sin5.terms()) EXPECT_EQ(m[0] & 1u, 1u);
  EXPECT_EQ(sin5.size(), 3u);  // s - 2 s c^2 + s c^4
  // The other angle and the free variable are untouched by the reduction.
  const TrigPoly x = TrigPoly::free_variable(ring, 0);
  EXPECT_EQ(times(times(x, x), s(1)).size(), 1u);
}

TEST(TrigTrigPoly, RingLawsOnRandomPolynomials) {
  Random random(14);
  for (int round = 0; round < 40; ++round) {
    const TrigPoly a = random_poly(random), b = random_poly(random), d = random_poly(random);
    EXPECT_TRUE(times(a, b) == times(b, a));
    EXPECT_TRUE(times(times(a, b), d) == times(a, times(b, d)));
    EXPECT_TRUE(times(a, plus(b, d)) == plus(times(a, b), times(a, d)));
    EXPECT_TRUE(plus(a, b) == plus(b, a));
    EXPECT_TRUE(minus(a, a).is_zero());
    EXPECT_TRUE(-(-a) == a);
    EXPECT_TRUE(plus(a, -a).is_zero());
    EXPECT_TRUE(times(a, k(1)) == a);
    EXPECT_TRUE(times(a, TrigPoly(ring)).is_zero());
  }
}

TEST(TrigTrigPoly, EvaluationOnTheCircleIsAHomomorphism) {
  Random random(15);
  const std::vector<std::vector<cln::cl_RA>> points{{cln::cl_RA(1) / 2, cln::cl_RA(2) / 3},
                                                    {cln::cl_RA(-3) / 7, 5}};
  for (int round = 0; round < 30; ++round) {
    const TrigPoly a = random_poly(random), b = random_poly(random);
    for (const auto& ts : points) {
      const cln::cl_RA x = cln::cl_RA(round - 7) / 3;
      EXPECT_EQ(value_at(times(a, b), ts, x), value_at(a, ts, x) * value_at(b, ts, x));
      EXPECT_EQ(value_at(plus(a, b), ts, x), value_at(a, ts, x) + value_at(b, ts, x));
    }
  }
}

TEST(TrigTrigPoly, EqualValuesHaveOneForm) {
  const TrigPoly s2 = times(s(0), s(0));
  const TrigPoly one_minus_c2 = minus(k(1), times(c(0), c(0)));
  EXPECT_TRUE(times(s2, s2) == times(one_minus_c2, one_minus_c2));
  // The same terms added in another order, or cancelled and added back.
  TrigPoly forward(ring), backward(ring);
  std::vector<Monomial> monomials;
  for (std::uint32_t e = 0; e < 300; ++e) monomials.push_back({e << 1, 0, e % 3});
  for (std::size_t i = 0; i < monomials.size(); ++i) forward.add_term(monomials[i], Surd(1));
  for (std::size_t i = 0; i < monomials.size(); ++i) {  // cancel 200, beyond compaction
    if (i % 3 != 0) forward.add_term(monomials[i], Surd(-1));
  }
  for (std::size_t i = monomials.size(); i-- > 0;)
    if (i % 3 == 0) backward.add_term(monomials[i], Surd(1));
  EXPECT_EQ(forward.size(), 100u);
  EXPECT_TRUE(forward == backward);
  EXPECT_FALSE(forward == plus(backward, c(1)));
}

TEST(TrigTrigPoly, TermsConstantsAndOne) {
  TrigPoly p(ring);
  EXPECT_TRUE(p.is_zero() && p.is_constant() && !p.is_one());
  EXPECT_TRUE(p.constant_value().is_zero());
  p.add_term(Monomial{2, 0, 0}, Surd(3));
  p.add_term(Monomial{0, 0, 0}, Surd(5));
  p.add_term(Monomial{0, 1, 0}, Surd(0));  // a zero term is not added
  EXPECT_EQ(p.size(), 2u);
  std::vector<Surd> in_order;
  for (const auto& [m, coefficient] : p.terms()) in_order.push_back(coefficient);
  EXPECT_EQ(in_order, (std::vector<Surd>{Surd(3), Surd(5)}));  // order first added
  p.add_term(Monomial{2, 0, 0}, Surd(-3));
  EXPECT_TRUE(p.is_constant());
  EXPECT_EQ(p.constant_value(), Surd(5));
  EXPECT_FALSE(p.is_one());
  EXPECT_TRUE(k(1).is_one());
  EXPECT_FALSE(TrigPoly::constant(ring, Surd::square_root(2)).is_one());
}

TEST(TrigTrigPoly, PowersByRepeatedSquaring) {
  Budget budget;
  const TrigPoly p = plus(c(0), times(k(2), s(1)));
  EXPECT_TRUE(power(p, 0, budget) == k(1));
  EXPECT_TRUE(power(p, 1, budget) == p);
  EXPECT_TRUE(power(p, 5, budget) == times(times(times(p, p), times(p, p)), p));
  // 1^13 is not computed but charged as its 3 + 3 products would be.
  Budget ones;
  EXPECT_TRUE(power(k(1), 13, ones) == k(1));
  EXPECT_EQ(ones.spent(), 6 * product_cost(k(1), k(1)));
}

TEST(TrigTrigPoly, DeMoivreForComplexPolynomials) {
  Budget budget;
  const ComplexTrigPoly z{c(0), s(0)};
  const ComplexTrigPoly z2 = power(z, 2, budget);
  EXPECT_TRUE(z2.re == minus(times(k(2), times(c(0), c(0))), k(1)));  // cos 2u = 2c^2 - 1
  EXPECT_TRUE(z2.im == times(k(2), times(s(0), c(0))));               // sin 2u = 2sc
  const ComplexTrigPoly z7 = multiply(power(z, 3, budget), power(z, 4, budget), budget);
  EXPECT_TRUE(z7.re == power(z, 7, budget).re && z7.im == power(z, 7, budget).im);
  EXPECT_TRUE(plus(times(z7.re, z7.re), times(z7.im, z7.im)) == k(1));  // |e^{7iu}| = 1
  const ComplexTrigPoly z0 = power(z, 0, budget);
  EXPECT_TRUE(z0.re == k(1) && z0.im.is_zero());
}

TEST(TrigTrigPoly, WorkIsChargedBeforeMultiplying) {
  const TrigPoly a = plus(c(0), s(1)), b = plus(plus(c(1), s(0)), k(3));
  EXPECT_EQ(product_cost(a, b), product_cost(b, a));
  EXPECT_EQ(product_cost(a, TrigPoly(ring)), 0u);
  Budget exact(product_cost(a, b));
  (void)multiply(a, b, exact);
  EXPECT_EQ(exact.spent(), product_cost(a, b));
  Budget short_one(product_cost(a, b) - 1);
  EXPECT_THROW((void)multiply(a, b, short_one), BudgetExceeded);
  EXPECT_EQ(short_one.spent(), 0u);
  // A degree past 2^28 is refused rather than overflowing the exponent words.
  TrigPoly high(ring);
  high.add_term(Monomial{(1u << 28) << 1, 0, 0}, Surd(1));
  Budget budget;
  EXPECT_THROW((void)multiply(high, high, budget), BudgetExceeded);
}

}  // namespace
}  // namespace dc::trig

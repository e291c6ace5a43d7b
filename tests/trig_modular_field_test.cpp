// The modular field against brute force over small primes p = 3 (mod 4):
// inverses, powers, square roots where they exist and refusal where they do
// not, Gaussian numbers, the parametrized unit circle, factoring and prime
// choice. (tests/trig_modular_check_test.cpp tests the field at 127 bits.)

#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include <cln/integer.h>
#include <gtest/gtest.h>

#include "trig/modular_field.hpp"

namespace dc::trig::modular {
namespace {

const std::vector<long> small_primes{3, 7, 11, 19, 23, 31, 43};

bool is_prime(long n) {
  if (n < 2) return false;
  for (long d = 2; d * d <= n; ++d)
    if (n % d == 0) return false;
  return true;
}

std::vector<cln::cl_MI> elements(const Field& field) {
  std::vector<cln::cl_MI> all;
  for (long n = 0; cln::cl_I(n) < field.prime(); ++n) all.push_back(field.from_integer(n));
  return all;
}

TEST(TrigModularFieldSmall, OnlyPrimesThreeModFourAreModuli) {
  for (long n : {-5L, 0L, 1L, 2L, 5L, 13L, 15L, 27L, 35L})
    EXPECT_THROW(Field{cln::cl_I(n)}, std::invalid_argument) << n;
  for (long p : small_primes) EXPECT_NO_THROW(Field{cln::cl_I(p)}) << p;
  const Field f7(7);
  EXPECT_EQ(f7.bits(), 3u);
  EXPECT_EQ(f7.representative(f7.from_integer(-1)), 6);
  EXPECT_TRUE(cln::zerop(f7.from_integer(14)));
}

TEST(TrigModularFieldSmall, InversesAndPowersAgreeWithBruteForce) {
  for (long p : small_primes) {
    const Field field(p);
    EXPECT_FALSE(field.inverse(field.zero()).has_value());
    EXPECT_FALSE(field.power(field.zero(), -1).has_value());
    EXPECT_EQ(*field.power(field.zero(), 0), field.one());
    for (const cln::cl_MI& a : elements(field)) {
      if (!cln::zerop(a)) {
        ASSERT_TRUE(field.inverse(a).has_value());
        EXPECT_EQ(*field.inverse(a) * a, field.one());
      }
      cln::cl_MI repeated = field.one();
      for (long n = 1; n <= 6; ++n) {
        repeated = repeated * a;
        EXPECT_EQ(*field.power(a, n), repeated) << p << " " << n;
        if (!cln::zerop(a)) {
          EXPECT_EQ(*field.power(a, -n) * repeated, field.one());
        }
      }
      EXPECT_EQ(*field.power(a, p), a);  // Fermat
    }
  }
}

TEST(TrigModularFieldSmall, SquareRootsExactlyOfTheSquares) {
  for (long p : small_primes) {
    const Field field(p);
    std::set<cln::cl_I> squares;
    for (const cln::cl_MI& x : elements(field)) squares.insert(field.representative(x * x));
    EXPECT_EQ(squares.size(), static_cast<std::size_t>((p + 1) / 2));
    for (const cln::cl_MI& a : elements(field)) {
      const auto root = field.square_root(a);
      EXPECT_EQ(root.has_value(), squares.count(field.representative(a)) == 1) << p;
      if (root) {
        EXPECT_EQ(*root * *root, a);
      }
    }
    EXPECT_FALSE(field.square_root(field.from_integer(-1)).has_value());  // p = 3 (mod 4)
  }
}

TEST(TrigModularFieldSmall, RationalsMapUnlessPDividesTheDenominator) {
  const Field field(11);
  EXPECT_FALSE(field.from_rational(cln::cl_RA(3) / 22).has_value());
  for (const cln::cl_RA& q : {cln::cl_RA(3) / 7, cln::cl_RA(-2) / 3, cln::cl_RA(5)}) {
    const auto image = field.from_rational(q);
    ASSERT_TRUE(image.has_value());
    EXPECT_EQ(*image * field.from_integer(cln::denominator(q)),
              field.from_integer(cln::numerator(q)));
  }
}

TEST(TrigModularFieldSmall, GaussianNumbersFormAField) {
  const Field field(7);
  std::vector<Gaussian> all;
  for (const cln::cl_MI& re : elements(field))
    for (const cln::cl_MI& im : elements(field)) all.push_back({re, im});
  for (const Gaussian& z : all) {
    const bool zero = cln::zerop(z.re) && cln::zerop(z.im);
    const auto inverse_z = inverse(field, z);
    ASSERT_EQ(inverse_z.has_value(), !zero);  // no zero divisors: -1 is not a square
    if (zero) continue;
    const Gaussian one = multiply(z, *inverse_z);
    EXPECT_TRUE(one.re == field.one() && cln::zerop(one.im));
    EXPECT_TRUE(square(z).re == multiply(z, z).re && square(z).im == multiply(z, z).im);
    EXPECT_EQ(multiply(z, conjugate(z)).re, z.re * z.re + z.im * z.im);
    Gaussian repeated{field.one(), field.zero()};
    for (long n = 1; n <= 5; ++n) {
      repeated = multiply(repeated, z);
      const Gaussian up = *power(field, z, n);
      const Gaussian down = multiply(*power(field, z, -n), repeated);
      EXPECT_TRUE(up.re == repeated.re && up.im == repeated.im);
      EXPECT_TRUE(down.re == field.one() && cln::zerop(down.im));
    }
  }
  EXPECT_FALSE(power(field, {field.zero(), field.zero()}, -2).has_value());
}

TEST(TrigModularFieldSmall, TangentHalfAngleCoversTheCircleButOnePoint) {
  for (long p : small_primes) {
    const Field field(p);
    std::set<std::pair<cln::cl_I, cln::cl_I>> circle, reached;
    for (const cln::cl_MI& x : elements(field))
      for (const cln::cl_MI& y : elements(field))
        if (x * x + y * y == field.one())
          circle.emplace(field.representative(x), field.representative(y));
    EXPECT_EQ(circle.size(), static_cast<std::size_t>(p + 1));
    const std::vector<cln::cl_MI> ts = elements(field);
    const std::vector<UnitPoint> batch = unit_points_from_t(field, ts);
    for (std::size_t i = 0; i < ts.size(); ++i) {
      const UnitPoint point = unit_point_from_t(field, ts[i]);
      EXPECT_TRUE(batch[i].cos == point.cos && batch[i].sin == point.sin);
      reached.emplace(field.representative(point.cos), field.representative(point.sin));
    }
    // t -> (cos, sin) is one-to-one onto the circle without (-1, 0).
    EXPECT_EQ(reached.size(), ts.size());
    circle.erase({cln::cl_I(p - 1), cln::cl_I(0)});
    EXPECT_EQ(reached, circle);
  }
}

TEST(TrigModularFieldSmall, RandomSourceIsSeededAndBounded) {
  DeterministicRng a(42), b(42);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(a.next_word(), b.next_word());
  EXPECT_THROW((void)a.random_below(0), std::invalid_argument);
  EXPECT_THROW((void)a.random_below(-3), std::invalid_argument);
  std::set<cln::cl_I> seen;
  for (int i = 0; i < 200; ++i) {
    const cln::cl_I r = a.random_below(7);
    ASSERT_TRUE(r >= 0 && r < 7);
    seen.insert(r);
    EXPECT_LT(a.random_bits(70), cln::expt_pos(cln::cl_I(2), 70));
  }
  EXPECT_EQ(seen.size(), 7u);
  EXPECT_EQ(a.random_bits(0), 0);
}

TEST(TrigModularFieldSmall, FactoringAndPrimalityAgreeWithBruteForce) {
  EXPECT_THROW((void)factor_by_trial_division(0), std::invalid_argument);
  for (long n = 1; n <= 3000; ++n) {
    const auto factors = factor_by_trial_division(n);
    ASSERT_TRUE(factors.has_value());
    cln::cl_I product = 1;
    cln::cl_I previous = 1;
    for (const PrimePower& f : *factors) {
      EXPECT_TRUE(is_prime(cln::cl_I_to_long(f.prime)) && f.prime > previous) << n;
      previous = f.prime;
      product = product * cln::expt_pos(f.prime, static_cast<uintL>(f.exponent));
    }
    EXPECT_EQ(product, n);
    if (n >= 2) {
      EXPECT_EQ(probable_prime(n), is_prime(n)) << n;
    }
  }
}

TEST(TrigModularFieldSmall, SquareRootsAreOneHomomorphism) {
  const Field field(23);  // 2 and 3 are squares mod 23, 5 is not
  EXPECT_FALSE(SquareRoots::create(field, std::vector<cln::cl_I>{5}).has_value());
  EXPECT_FALSE(SquareRoots::create(field, std::vector<cln::cl_I>{23}).has_value());
  const auto roots = SquareRoots::create(field, std::vector<cln::cl_I>{2, 3});
  ASSERT_TRUE(roots.has_value());
  EXPECT_THROW((void)roots->root_of_prime(7), std::out_of_range);
  for (long n = 1; n <= 400; ++n) {
    const std::vector<PrimePower> factors = *factor_by_trial_division(n);
    bool odd_other = false;
    for (const PrimePower& f : factors) odd_other |= f.exponent % 2 == 1 && f.prime > 3;
    if (odd_other) {
      EXPECT_THROW((void)roots->root_of_factored(field, factors), std::out_of_range) << n;
      continue;
    }
    const cln::cl_MI r = roots->root_of_factored(field, factors);
    EXPECT_EQ(r * r, field.from_integer(n)) << n;
  }
  // sqrt(2) * sqrt(3) and sqrt(6) are one image.
  EXPECT_EQ(roots->root_of_prime(2) * roots->root_of_prime(3),
            roots->root_of_factored(field, *factor_by_trial_division(6)));
}

TEST(TrigModularFieldSmall, ChosenPrimesMakeTheGivenPrimesSquares) {
  for (const std::vector<cln::cl_I>& wanted :
       {std::vector<cln::cl_I>{}, {2}, {3, 5}, {2, 3, 5, 7, 7}, {13, 17, 65537}}) {
    DeterministicRng rng(9), again(9);
    const auto p = choose_prime(rng, wanted, 40);
    ASSERT_TRUE(p.has_value());
    EXPECT_EQ(p, choose_prime(again, wanted, 40));  // deterministic in the seed
    EXPECT_GE(cln::integer_length(*p), 40u);
    const Field field(*p);  // a prime = 3 (mod 4), or this throws
    for (const cln::cl_I& q : wanted) EXPECT_TRUE(field.square_root(field.from_integer(q)));
  }
  // The primes below 1000 multiply to more than 1024 bits.
  std::vector<cln::cl_I> many;
  for (long n = 2; n < 1000; ++n)
    if (is_prime(n)) many.emplace_back(n);
  DeterministicRng rng(1);
  EXPECT_FALSE(choose_prime(rng, many).has_value());
}

}  // namespace
}  // namespace dc::trig::modular

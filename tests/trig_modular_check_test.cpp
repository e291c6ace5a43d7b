// Tests of the independent modular identity check (docs/architecture.md, "The kernel's
// mathematics") and of the modular field it is built on.

#include <array>
#include <string>
#include <vector>

#include <cln/integer.h>
#include <cln/integer_io.h>
#include <cln/numtheory.h>
#include <gtest/gtest.h>

#include "support/test_support.hpp"
#include "trig/modular_check.hpp"
#include "trig/modular_field.hpp"

namespace {

using dc::trig::modular_check;
using dc::trig::ModularCheck;
using GiNaC::ex;
using GiNaC::numeric;
using Outcome = ModularCheck::Outcome;
namespace mod = dc::trig::modular;

// Exact square roots: GiNaC keeps pow(ex, ex(1/2)) symbolic, whereas
// sqrt(numeric) would be a float.
ex root(int n) { return GiNaC::pow(ex(n), ex(numeric(1, 2))); }

Outcome outcome_of(const ex& lhs, const ex& rhs, std::uint64_t seed = 1) {
  return modular_check(lhs, rhs, seed).outcome;
}

class TrigModularCheck : public ::testing::Test {
 protected:
  GiNaC::symbol x{"x"};
  GiNaC::symbol y{"y"};
};

// --- true identities ---------------------------------------------------------

TEST_F(TrigModularCheck, PythagorasIsZero) {
  const ModularCheck result = modular_check(pow(sin(x), 2) + pow(cos(x), 2), 1, 7);
  EXPECT_EQ(result.outcome, Outcome::zero_at_all_points) << result.detail;
  EXPECT_EQ(result.points, 4);
  EXPECT_GE(result.prime_bits, 127u);
}

TEST_F(TrigModularCheck, AngleSumFormulasAreZero) {
  EXPECT_EQ(outcome_of(sin(x + y), sin(x) * cos(y) + cos(x) * sin(y)), Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(cos(x + y), cos(x) * cos(y) - sin(x) * sin(y)), Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(sin(x - y), sin(x) * cos(y) - cos(x) * sin(y)), Outcome::zero_at_all_points);
}

TEST_F(TrigModularCheck, HalfAngleIsZero) {
  EXPECT_EQ(outcome_of(pow(cos(x / 2), 2), (1 + cos(x)) / 2), Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(sin(x), 2 * sin(x / 2) * cos(x / 2)), Outcome::zero_at_all_points);
  // Mixed denominators: the base angle is x/6.
  EXPECT_EQ(outcome_of(cos(x / 3 + x / 2), cos(x / 3) * cos(x / 2) - sin(x / 3) * sin(x / 2)),
            Outcome::zero_at_all_points);
}

TEST_F(TrigModularCheck, MultipleAngleIsZero) {
  EXPECT_EQ(outcome_of(sin(3 * x), 3 * sin(x) - 4 * pow(sin(x), 3)), Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(cos(-2 * x), 2 * pow(cos(x), 2) - 1), Outcome::zero_at_all_points);
}

TEST_F(TrigModularCheck, ShiftsByMultiplesOfPiAreZero) {
  EXPECT_EQ(outcome_of(sin(x + GiNaC::Pi / 2), cos(x)), Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(cos(x - GiNaC::Pi), -cos(x)), Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(sin(x + GiNaC::Pi / 4), (sin(x) + cos(x)) * root(2) / 2),
            Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(cos(x + GiNaC::Pi / 3), cos(x) / 2 - sin(x) * root(3) / 2),
            Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(sin(x + 7 * GiNaC::Pi), -sin(x)), Outcome::zero_at_all_points);
}

TEST_F(TrigModularCheck, ShiftByPiOver12MatchesRadicals) {
  const ex cos15 = (root(6) + root(2)) / 4;
  const ex sin15 = (root(6) - root(2)) / 4;
  EXPECT_EQ(outcome_of(cos(x + GiNaC::Pi / 12), cos(x) * cos15 - sin(x) * sin15),
            Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(sin(x - 5 * GiNaC::Pi / 12), sin(x) * sin15 - cos(x) * cos15),
            Outcome::zero_at_all_points);
  // GiNaC rewrites cos(Pi/12) itself, as 1/12*(3+sqrt(3))*sqrt(6) or so; the
  // images must agree with e^{i pi/12} built from sqrt(2) and sqrt(3).
  EXPECT_EQ(outcome_of(cos(x + GiNaC::Pi / 12),
                       cos(x) * cos(GiNaC::Pi / 12) - sin(x) * sin(GiNaC::Pi / 12)),
            Outcome::zero_at_all_points);
}

TEST_F(TrigModularCheck, SquareRootsAreConsistent) {
  EXPECT_EQ(outcome_of(root(2) * root(3), root(6)), Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(GiNaC::pow(ex(2), ex(numeric(-1, 2))), root(2) / 2),
            Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(GiNaC::pow(ex(numeric(3, 2)), ex(numeric(1, 2))), root(6) / 2),
            Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(GiNaC::pow(ex(2), ex(numeric(3, 2))), 2 * root(2)),
            Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(pow(root(5) + 1, 2), 6 + 2 * root(5)), Outcome::zero_at_all_points);
}

TEST_F(TrigModularCheck, TangentAdditionIsZero) {
  EXPECT_EQ(outcome_of(tan(x + y), (tan(x) + tan(y)) / (1 - tan(x) * tan(y))),
            Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(tan(x), sin(x) / cos(x)), Outcome::zero_at_all_points);
}

TEST_F(TrigModularCheck, BareSymbolsAndPiArePolynomialVariables) {
  EXPECT_EQ(outcome_of(pow(x + GiNaC::Pi, 2), x * x + 2 * x * GiNaC::Pi + GiNaC::Pi * GiNaC::Pi),
            Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(x * sin(x), x * sin(x)), Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(x / y * y, x), Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(x * y / (x + y), y - y * y / (x + y)), Outcome::zero_at_all_points);
  // x, sin x and Pi are independent: none of these hold as functions.
  EXPECT_EQ(outcome_of(x, sin(x)), Outcome::nonzero);
  EXPECT_EQ(outcome_of(GiNaC::Pi, numeric(355, 113)), Outcome::nonzero);
}

// --- false identities --------------------------------------------------------

TEST_F(TrigModularCheck, FalseIdentitiesAreNonzero) {
  EXPECT_EQ(outcome_of(pow(sin(x), 2), 1 - cos(x)), Outcome::nonzero);
  EXPECT_EQ(outcome_of(sin(12 * x), 0), Outcome::nonzero);
  EXPECT_EQ(outcome_of(sin(x + y), sin(x) + sin(y)), Outcome::nonzero);
  EXPECT_EQ(outcome_of(root(2) * root(3), -root(6)), Outcome::nonzero);
}

TEST_F(TrigModularCheck, TinyConstantDifferenceIsNonzero) {
  const ex tiny = GiNaC::pow(ex(10), -30);  // exact 10^-30, not a float
  const ModularCheck result = modular_check(pow(sin(x), 2) + pow(cos(x), 2), 1 + tiny, 3);
  EXPECT_EQ(result.outcome, Outcome::nonzero);
  EXPECT_EQ(result.detail, "lhs - rhs is nonzero mod p at the 1st random point");
  EXPECT_EQ(result.points, 1);
}

// --- determinism -------------------------------------------------------------

TEST_F(TrigModularCheck, SameSeedGivesSameResult) {
  const ex lhs = pow(sin(x), 2) + sin(y);
  const ex rhs = 1 - cos(x);
  const ModularCheck first = modular_check(lhs, rhs, 12345);
  const ModularCheck second = modular_check(lhs, rhs, 12345);
  EXPECT_EQ(first.outcome, Outcome::nonzero);
  EXPECT_EQ(first.outcome, second.outcome);
  EXPECT_EQ(first.detail, second.detail);
  EXPECT_EQ(first.prime_bits, second.prime_bits);
  EXPECT_EQ(first.points, second.points);
  // The values depend on symbol names, not on GiNaC's creation order.
  const GiNaC::symbol y_again("y");
  const GiNaC::symbol x_again("x");
  const ModularCheck renamed =
      modular_check(pow(sin(x_again), 2) + sin(y_again), 1 - cos(x_again), 12345);
  EXPECT_EQ(renamed.detail, first.detail);
}

TEST_F(TrigModularCheck, DifferentSeedsAgreeOnTruth) {
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    EXPECT_EQ(outcome_of(cos(x + GiNaC::Pi / 12),
                         cos(x) * (root(6) + root(2)) / 4 - sin(x) * (root(6) - root(2)) / 4, seed),
              Outcome::zero_at_all_points)
        << "seed " << seed;
    EXPECT_EQ(outcome_of(pow(sin(x), 2), 1 - cos(x), seed), Outcome::nonzero) << "seed " << seed;
  }
}

// One random prime per run (issue 18): every check of the process draws its
// points modulo the same prime, which has square roots of 2 and 3.
TEST_F(TrigModularCheck, OnePrimePerRun) {
  const ModularCheck first = modular_check(pow(sin(x), 2), 1 - cos(x), 1);
  const ModularCheck second = modular_check(cos(x + GiNaC::Pi / 12), sin(y), 99);
  ASSERT_GE(first.prime_bits, 127u);
  EXPECT_EQ(first.prime, second.prime);
  const ModularCheck with_root = modular_check(root(2) * root(3), root(6), 5);
  EXPECT_EQ(with_root.outcome, Outcome::zero_at_all_points);
  EXPECT_EQ(with_root.prime, first.prime);
}

// --- outside the evaluator ---------------------------------------------------

TEST_F(TrigModularCheck, UnsupportedInputIsNotEvaluable) {
  const auto expect_not_evaluable = [](const ex& lhs, const std::string& fragment) {
    const ModularCheck result = modular_check(lhs, 0, 1);
    EXPECT_EQ(result.outcome, Outcome::not_evaluable) << lhs;
    EXPECT_NE(result.detail.find(fragment), std::string::npos) << result.detail;
  };
  expect_not_evaluable(sin(pow(x, 2)), "sin(x^2)");
  expect_not_evaluable(sin(x * y), "rational-linear");
  expect_not_evaluable(sin(ex(3)), "radians");
  expect_not_evaluable(sin(x + 1), "radians");
  // Not cos(Pi/5): GiNaC itself rewrites that as 1/4+1/4*sqrt(5).
  expect_not_evaluable(cos(GiNaC::Pi / 7), "is not a multiple of pi/12");
  expect_not_evaluable(sin(GiNaC::Pi / 5), "constant angle 1/5*Pi is not a multiple of pi/12");
  expect_not_evaluable(cos(x + GiNaC::Pi / 5), "1/5*Pi");
  ex roots = 0;
  for (int k = 1; k <= 7; ++k) roots += GiNaC::sqrt(x + k);
  expect_not_evaluable(roots, "more than 6 distinct square roots of non-constants");
  expect_not_evaluable(GiNaC::pow(ex(-2), ex(numeric(1, 2))), "negative");
  expect_not_evaluable(GiNaC::pow(ex(2), ex(numeric(1, 3))), "half-integer");
  expect_not_evaluable(GiNaC::pow(x, y), "symbolic exponent");
  expect_not_evaluable(sin(x) + numeric(0.5), "floating-point");
  expect_not_evaluable(sin(numeric(0.5) * x), "not exact rational");
  expect_not_evaluable(x + GiNaC::I, "complex");
  expect_not_evaluable(GiNaC::exp(x), "function other than");
  expect_not_evaluable(GiNaC::Euler + x, "constant other than Pi");
}

TEST_F(TrigModularCheck, VanishingDenominatorIsNotEvaluable) {
  const ModularCheck result = modular_check(1 / (pow(sin(x), 2) + pow(cos(x), 2) - 1), 0, 1);
  EXPECT_EQ(result.outcome, Outcome::not_evaluable);
  EXPECT_NE(result.detail.find("a denominator vanished at every sampled point"), std::string::npos)
      << result.detail;
  EXPECT_EQ(result.points, 0);
}

TEST_F(TrigModularCheck, HostileAngleIsRejectedWithoutExpanding) {
  const ModularCheck result = modular_check(sin(pow(x + 1, 10000)), 0, 1);
  EXPECT_EQ(result.outcome, Outcome::not_evaluable);
}

// --- size --------------------------------------------------------------------

TEST_F(TrigModularCheck, HugeAngleCoefficientIsZero) {
  const ex huge = numeric(cln::expt_pos(cln::cl_I(10), 999));
  EXPECT_EQ(outcome_of(pow(sin(huge * x), 2) + pow(cos(huge * x), 2), 1),
            Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(sin(2 * x / huge), 2 * sin(x / huge) * cos(x / huge)),
            Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(sin(huge * x), sin((huge + 1) * x)), Outcome::nonzero);
}

// The product of 2000 rotations about alternating axes, each entry a sum of
// products of the previous entries and never expanded: as a tree it is
// exponentially large; as a DAG it is small.
TEST_F(TrigModularCheck, RotationChainDagIsZero) {
  using Matrix = std::array<std::array<ex, 3>, 3>;
  Matrix product;
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) product[r][c] = r == c ? 1 : 0;
  }
  constexpr std::size_t rotations = 2000;
  std::vector<GiNaC::symbol> angles;
  for (std::size_t i = 0; i < rotations; ++i) angles.emplace_back("t" + std::to_string(i));
  for (std::size_t i = 0; i < rotations; ++i) {
    const ex c = cos(angles[i]);
    const ex s = sin(angles[i]);
    // Right-multiply by a rotation in the plane of axes (a, b).
    const std::size_t a = i % 2 == 0 ? 0 : 1;
    const std::size_t b = i % 2 == 0 ? 1 : 2;
    for (std::size_t r = 0; r < 3; ++r) {
      const ex pa = product[r][a];
      const ex pb = product[r][b];
      product[r][a] = pa * c + pb * s;
      product[r][b] = pb * c - pa * s;
    }
  }
  ex diagonal = 0;
  ex off_diagonal = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    diagonal += product[0][k] * product[0][k];
    off_diagonal += product[0][k] * product[1][k];
  }
  const ModularCheck result = modular_check(diagonal, 1, 5);
  EXPECT_EQ(result.outcome, Outcome::zero_at_all_points) << result.detail;
  EXPECT_EQ(modular_check(off_diagonal, 0, 5).outcome, Outcome::zero_at_all_points);
  EXPECT_EQ(modular_check(diagonal, 1 + cos(angles[7]), 5).outcome, Outcome::nonzero);
}

// A chain nested 20000 levels deep (Horner's rule in sin x, two levels per
// step) is compiled without recursion.
TEST_F(TrigModularCheck, DeepNestingIsZero) {
  ex with_sine = 0;
  ex with_cosine = 0;
  for (int i = 0; i < 10000; ++i) {
    with_sine = with_sine * pow(sin(x), 2) + (i % 3) - x;
    with_cosine = with_cosine * (1 - pow(cos(x), 2)) + (i % 3) - x;
  }
  EXPECT_EQ(outcome_of(with_sine, with_cosine), Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(with_sine, with_cosine + 1), Outcome::nonzero);
}

// A DAG too large to print as a tree is named in a shortened reason.
TEST_F(TrigModularCheck, ReasonForAHugeDagIsShort) {
  ex e = sin(x);
  for (int i = 0; i < 200; ++i) e = e * e + y;  // 2^200 leaves as a tree
  const ModularCheck result = modular_check(sin(e), 0, 1);
  EXPECT_EQ(result.outcome, Outcome::not_evaluable);
  EXPECT_LT(result.detail.size(), 400u);
  EXPECT_NE(result.detail.find("rational-linear"), std::string::npos);
  EXPECT_EQ(modular_check(e, e + 0 * y, 1).outcome, Outcome::zero_at_all_points);
}

// --- the field -----------------------------------------------------------------

// --- one prime per run -------------------------------------------------------

TEST_F(TrigModularCheck, PrimeIsChosenOncePerProcess) {
  // The first check of the process may choose the run's prime; no check
  // after it chooses another or runs a primality test, whatever its symbols
  // and angles (15 degrees needs the roots of 2 and 3 the run's prime has).
  const ModularCheck first = modular_check(sin(x), sin(x), 1);
  ASSERT_EQ(first.outcome, Outcome::zero_at_all_points) << first.detail;
  const std::uint64_t tests_before = mod::probable_prime_calls();
  for (std::uint64_t seed = 2; seed < 40; ++seed) {
    const ModularCheck result =
        modular_check(sin(x + y + GiNaC::Pi / 12),
                      sin(x) * cos(y + GiNaC::Pi / 12) + cos(x) * sin(y + GiNaC::Pi / 12), seed);
    ASSERT_EQ(result.outcome, Outcome::zero_at_all_points) << result.detail;
    EXPECT_TRUE(cln::equal(result.prime, first.prime));
  }
  EXPECT_EQ(mod::probable_prime_calls(), tests_before);
  EXPECT_EQ(dc::trig::run_prime_choices(), 1u);
}

TEST_F(TrigModularCheck, SharedPrimeStillRefutesFalseIdentities) {
  // The same prime for every claim, yet each false identity is caught.
  for (std::uint64_t seed = 1; seed < 30; ++seed) {
    EXPECT_EQ(outcome_of(pow(sin(x), 2), 1 - cos(x), seed), Outcome::nonzero);
    EXPECT_EQ(outcome_of(sin(x + y), sin(x) * cos(y) - cos(x) * sin(y), seed), Outcome::nonzero);
    EXPECT_EQ(outcome_of(cos(x + GiNaC::Pi / 12), cos(x) - sin(x) / 12, seed), Outcome::nonzero);
  }
  EXPECT_EQ(dc::trig::run_prime_choices(), 1u);
}

TEST_F(TrigModularCheck, RadicandWithoutRootUnderTheRunPrimeGetsItsOwn) {
  // sqrt(7) has a square root modulo only half the primes; whichever way,
  // the check evaluates and decides.
  EXPECT_EQ(outcome_of(root(7) * root(7), 7), Outcome::zero_at_all_points);
  EXPECT_EQ(outcome_of(root(7) * sin(x), root(5) * sin(x)), Outcome::nonzero);
}

TEST(TrigModularBound, UnionBoundOverTheClaimsOfARun) {
  // One claim of degree below 2^7, 4 points, p >= 2^126: 4 * (7 - 126).
  EXPECT_DOUBLE_EQ(dc::trig::survival_bound_log2(1, 128, 4, 127), -476.0);
  // 2^30 claims (a billion) add 30 to the exponent.
  EXPECT_DOUBLE_EQ(dc::trig::survival_bound_log2(std::uint64_t{1} << 30, 128, 4, 127), -446.0);
  // The README states these two numbers.
  const std::string readme = dc::test::read_text(std::string(DERIVCHECK_SOURCE_DIR) + "/README.md");
  EXPECT_NE(readme.find("2⁻⁴⁷⁶"), std::string::npos);
  EXPECT_NE(readme.find("2⁻⁴⁴⁶"), std::string::npos);
}

TEST(TrigModularField, UnitPointsLieOnTheCircle) {
  mod::DeterministicRng rng(3);
  const mod::Field field(*mod::choose_prime(rng, {}));
  EXPECT_EQ(cln::mod(field.prime(), 4), 3);
  for (int i = 0; i < 10; ++i) {
    const mod::UnitPoint point = mod::unit_point_from_t(field, field.random_element(rng));
    EXPECT_EQ(point.cos * point.cos + point.sin * point.sin, field.one());
  }
}

TEST(TrigModularField, BatchUnitPointsMatchSingleOnes) {
  mod::DeterministicRng rng(6);
  const mod::Field field(*mod::choose_prime(rng, {}));
  std::vector<cln::cl_MI> ts;
  for (int i = 0; i < 5; ++i) ts.push_back(field.random_element(rng));
  ts.push_back(field.zero());
  const std::vector<mod::UnitPoint> batch = mod::unit_points_from_t(field, ts);
  ASSERT_EQ(batch.size(), ts.size());
  for (std::size_t k = 0; k < ts.size(); ++k) {
    const mod::UnitPoint single = mod::unit_point_from_t(field, ts[k]);
    EXPECT_EQ(batch[k].cos, single.cos);
    EXPECT_EQ(batch[k].sin, single.sin);
  }
  EXPECT_TRUE(mod::unit_points_from_t(field, {}).empty());
}

TEST(TrigModularField, GaussianPowersAndInverses) {
  mod::DeterministicRng rng(4);
  const mod::Field field(*mod::choose_prime(rng, {}));
  const mod::Gaussian z{field.random_element(rng), field.random_element(rng)};
  const mod::Gaussian z_cubed = mod::multiply(z, mod::multiply(z, z));
  const mod::Gaussian p3 = *mod::power(field, z, 3);
  EXPECT_EQ(p3.re, z_cubed.re);
  EXPECT_EQ(p3.im, z_cubed.im);
  const mod::Gaussian one = mod::multiply(*mod::power(field, z, -5), *mod::power(field, z, 5));
  EXPECT_EQ(one.re, field.one());
  EXPECT_EQ(one.im, field.zero());
  // On the unit circle the inverse is the conjugate.
  const mod::Gaussian u =
      mod::as_gaussian(mod::unit_point_from_t(field, field.random_element(rng)));
  const mod::Gaussian u_inverse = *mod::inverse(field, u);
  EXPECT_EQ(u_inverse.re, mod::conjugate(u).re);
  EXPECT_EQ(u_inverse.im, mod::conjugate(u).im);
  EXPECT_FALSE(mod::inverse(field, mod::Gaussian{field.zero(), field.zero()}).has_value());
  EXPECT_FALSE(field.inverse(field.zero()).has_value());
}

TEST(TrigModularField, PrimeMakesAllRadicandsSquares) {
  const std::vector<cln::cl_I> primes = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43};
  mod::DeterministicRng rng(5);
  const std::optional<cln::cl_I> prime = mod::choose_prime(rng, primes);
  ASSERT_TRUE(prime.has_value());
  const mod::Field field(*prime);
  EXPECT_GE(field.bits(), 127u);
  const std::optional<mod::SquareRoots> roots = mod::SquareRoots::create(field, primes);
  ASSERT_TRUE(roots.has_value());
  for (const cln::cl_I& q : primes) {
    const cln::cl_MI r = roots->root_of_prime(q);
    EXPECT_EQ(r * r, field.from_integer(q));
  }
  // sqrt(360) = sqrt(2^3 * 3^2 * 5) = 6 * sqrt(2) * sqrt(5).
  const std::vector<mod::PrimePower> factors = *mod::factor_by_trial_division(360);
  EXPECT_EQ(roots->root_of_factored(field, factors),
            field.from_integer(6) * roots->root_of_prime(2) * roots->root_of_prime(5));
}

TEST(TrigModularField, TrialDivisionFactorsOrRefuses) {
  const std::vector<mod::PrimePower> factors = *mod::factor_by_trial_division(360);
  ASSERT_EQ(factors.size(), 3u);
  EXPECT_EQ(factors[0].prime, 2);
  EXPECT_EQ(factors[0].exponent, 3u);
  EXPECT_EQ(factors[1].prime, 3);
  EXPECT_EQ(factors[1].exponent, 2u);
  EXPECT_EQ(factors[2].prime, 5);
  EXPECT_EQ(factors[2].exponent, 1u);
  EXPECT_TRUE(mod::factor_by_trial_division(1)->empty());
  const cln::cl_I mersenne61 = cln::expt_pos(cln::cl_I(2), 61) - 1;  // prime
  const cln::cl_I mersenne31 = cln::expt_pos(cln::cl_I(2), 31) - 1;  // prime
  ASSERT_EQ(mod::factor_by_trial_division(mersenne61)->size(), 1u);
  EXPECT_EQ(mod::factor_by_trial_division(65521 * mersenne31)->size(), 2u);
  EXPECT_FALSE(mod::factor_by_trial_division(mersenne61 * mersenne31).has_value());
  EXPECT_FALSE(mod::factor_by_trial_division(mersenne61 * mersenne61).has_value());
}

TEST(TrigModularField, FieldRejectsBadModulus) {
  EXPECT_THROW(mod::Field(cln::cl_I(13)), std::invalid_argument);  // 13 = 1 (mod 4)
  EXPECT_THROW(mod::Field(cln::cl_I(15)), std::invalid_argument);  // not prime
  EXPECT_NO_THROW(mod::Field(cln::cl_I(7)));
}

// The hand-written 128-bit test decides exactly CLN's predicate: random odd
// numbers of 65 to 128 bits, primes, products of two primes, and the strong
// pseudoprimes to the first 12 and 13 prime bases (Sorenson and Webster).
TEST(TrigModularField, ProbablePrimeIsClnsPredicate) {
  mod::DeterministicRng rng(20261212);
  std::size_t primes = 0;
  for (int k = 0; k < 1500; ++k) {
    const std::size_t bits = 65 + static_cast<std::size_t>(k % 64);
    const cln::cl_I n = cln::ash(cln::cl_I(1), static_cast<sintC>(bits - 1)) +
                        rng.random_bits(bits - 1) + (k % 2 == 0 ? 0 : 1);
    const bool expected = cln::isprobprime(n);
    primes += expected ? 1 : 0;
    ASSERT_EQ(mod::probable_prime(n), expected) << n;
    const cln::cl_I next = cln::nextprobprime(n);
    if (cln::integer_length(next) <= 128) {
      ASSERT_TRUE(mod::probable_prime(next)) << next;
    }
  }
  EXPECT_GT(primes, 10u);  // the sample holds primes as well as composites
  const cln::cl_I p64 = cln::nextprobprime(cln::expt_pos(cln::cl_I(2), 63));
  const cln::cl_I q64 = cln::nextprobprime(p64 + 1000);
  EXPECT_FALSE(mod::probable_prime(p64 * q64));
  EXPECT_TRUE(mod::probable_prime(cln::expt_pos(cln::cl_I(2), 127) - 1));
  EXPECT_TRUE(mod::probable_prime(cln::expt_pos(cln::cl_I(2), 89) - 1));
  EXPECT_FALSE(mod::probable_prime(cln::expt_pos(cln::cl_I(2), 128) - 1));
  EXPECT_FALSE(mod::probable_prime(cln::cl_I("318665857834031151167461")));
  EXPECT_FALSE(mod::probable_prime(cln::cl_I("3317044064679887385961981")));
  // Outside 2^64 ... 2^128 it is CLN's own test.
  EXPECT_TRUE(mod::probable_prime(cln::cl_I(7)));
  EXPECT_FALSE(mod::probable_prime(cln::cl_I(15)));
}

}  // namespace

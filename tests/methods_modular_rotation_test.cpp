// Tests of methods/modular_rotation: the elementary rotations mod p entry by
// entry, the order of the product in each convention, the error paths, and
// check_orthogonal_modular's points, outcomes, degree bounds and exponents.

#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "methods/modular_rotation.hpp"
#include "methods/rotation.hpp"
#include "trig/modular_field.hpp"

namespace dc::methods {
namespace {

namespace modular = trig::modular;
using cln::cl_MI;

const modular::Field& field() {
  static const modular::Field f = [] {
    modular::DeterministicRng rng(11);
    return modular::Field(*modular::choose_prime(rng, {}, 127));
  }();
  return f;
}

modular::UnitPoint point(int t) {
  return modular::unit_point_from_t(field(), field().from_integer(t));
}

bool equal(const ModularMatrix& m, const ModularMatrix& n) {
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      if (m[i][j] != n[i][j]) return false;
  return true;
}

ModularMatrix identity(const modular::Field& f = field()) {
  const cl_MI o = f.one(), z = f.zero();
  return {{{o, z, z}, {z, o, z}, {z, z, o}}};
}

TEST(EvaluateModular, EmptyChainIsTheIdentity) {
  EXPECT_TRUE(equal(evaluate_modular(AngleChain{}, field(), {}), identity()));
}

// M_x = [[1,0,0],[0,c,s],[0,-s,c]] and cyclically: y turns (z, x), z turns (x, y).
TEST(EvaluateModular, ElementaryRotationsHaveThePassiveSigns) {
  const modular::UnitPoint p = point(3);
  const cl_MI c = p.cos, s = p.sin, o = field().one(), z = field().zero();
  const ModularMatrix mx{{{o, z, z}, {z, c, s}, {z, -s, c}}};
  const ModularMatrix my{{{c, z, -s}, {z, o, z}, {s, z, c}}};
  const ModularMatrix mz{{{c, s, z}, {-s, c, z}, {z, z, o}}};
  const std::vector<modular::UnitPoint> points{p};
  for (const Convention convention : {Convention::intrinsic, Convention::extrinsic}) {
    EXPECT_TRUE(equal(evaluate_modular({{Axis::x}, {0}, 1, convention}, field(), points), mx));
    EXPECT_TRUE(equal(evaluate_modular({{Axis::y}, {0}, 1, convention}, field(), points), my));
    EXPECT_TRUE(equal(evaluate_modular({{Axis::z}, {0}, 1, convention}, field(), points), mz));
  }
}

ModularMatrix product(const ModularMatrix& a, const ModularMatrix& b) {
  ModularMatrix m = identity();
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      m[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  return m;
}

// Intrinsic x y is M_y(b) M_x(a); extrinsic x y is M_x(a) M_y(b).
TEST(EvaluateModular, IntrinsicMultipliesOnTheLeftExtrinsicOnTheRight) {
  const std::vector<modular::UnitPoint> points{point(2), point(5)};
  const auto single = [&](Axis axis, std::size_t k) {
    return evaluate_modular({{axis}, {0}, 1, Convention::intrinsic}, field(),
                            std::span(&points[k], 1));
  };
  const ModularMatrix mx = single(Axis::x, 0), my = single(Axis::y, 1);
  const auto chain = [&](Convention c) {
    return evaluate_modular({{Axis::x, Axis::y}, {0, 1}, 2, c}, field(), points);
  };
  EXPECT_TRUE(equal(chain(Convention::intrinsic), product(my, mx)));
  EXPECT_TRUE(equal(chain(Convention::extrinsic), product(mx, my)));
  EXPECT_FALSE(equal(product(my, mx), product(mx, my)));  // the test can tell them apart
}

TEST(EvaluateModular, TurningBackThroughTheSameAngleIsTheIdentity) {
  const modular::UnitPoint p = point(7);
  const std::vector<modular::UnitPoint> points{p, {p.cos, -p.sin}};  // a, then -a
  for (const Axis axis : {Axis::x, Axis::y, Axis::z}) {
    EXPECT_TRUE(
        equal(evaluate_modular({{axis, axis}, {0, 1}, 2, Convention::intrinsic}, field(), points),
              identity()));
  }
}

TEST(EvaluateModular, InconsistentChainsAreRejected) {
  const std::vector<modular::UnitPoint> one{point(2)};
  EXPECT_THROW((void)evaluate_modular({{Axis::x, Axis::y}, {0}, 1, {}}, field(), one),
               std::invalid_argument);  // one angle index per rotation
  EXPECT_THROW((void)evaluate_modular({{Axis::x}, {0}, 2, {}}, field(), one),
               std::invalid_argument);  // one point per angle
  EXPECT_THROW((void)evaluate_modular({{Axis::x}, {1}, 1, {}}, field(), one),
               std::invalid_argument);  // angle index out of range
}

TEST(CheckOrthogonalModular, MissingMatrixIsRejected) {
  EXPECT_THROW((void)check_orthogonal_modular(ModularMatrixFunction{}, {}), std::invalid_argument);
  const AngleChain chain{{Axis::x}, {0}, 1, {}};
  EXPECT_THROW((void)check_orthogonal_modular(chain, ModularOptions{1, -3, 127}),
               std::invalid_argument);
}

// Each point gives evaluate one unit point per angle, on the circle, once
// for both claims; a refuted claim stops counting, the other goes on.
TEST(CheckOrthogonalModular, ReflectionRefutesOnlyTheDeterminant) {
  const AngleChain chain{{Axis::z, Axis::x}, {0, 1}, 2, Convention::intrinsic};
  int calls = 0;
  ModularMatrixFunction reflected{
      2, 2, [&](const modular::Field& f, std::span<const modular::UnitPoint> points) {
        ++calls;
        EXPECT_EQ(points.size(), 2u);
        for (const auto& p : points) EXPECT_TRUE(p.cos * p.cos + p.sin * p.sin == f.one());
        ModularMatrix m = evaluate_modular(chain, f, points);
        for (cl_MI& e : m[1]) e = -e;
        return m;
      }};
  ModularOptions options;
  options.points = 5;
  const ModularOrthogonality result = check_orthogonal_modular(reflected, options);
  EXPECT_EQ(calls, 5);
  EXPECT_EQ(result.points, 5);
  EXPECT_FALSE(result.all_hold());
  ASSERT_EQ(result.claims.size(), 2u);
  EXPECT_EQ(result.claims[0].outcome, ModularOutcome::holds_at_all_points);
  EXPECT_EQ(result.claims[0].points_tested, 5);
  EXPECT_TRUE(result.claims[0].detail.empty());
  EXPECT_EQ(result.claims[1].statement, "det(R) = 1");
  EXPECT_EQ(result.claims[1].outcome, ModularOutcome::refuted);
  EXPECT_EQ(result.claims[1].points_tested, 1);
  EXPECT_EQ(result.claims[1].probability_exponent, 0u);
  EXPECT_EQ(result.claims[1].detail, "det(R) is not 1 at point 1 of 5 (mod a " +
                                         std::to_string(result.prime_bits) + "-bit prime)");
}

ModularMatrixFunction identity_function(std::uint64_t entry_degree) {
  return {0, entry_degree,
          [](const modular::Field& f, std::span<const modular::UnitPoint>) { return identity(f); }};
}

// d = 4n and 6n with n at least 1; exponent k * (bits - 1 - ceil(log2 d)),
// capped at 100. One point of a 70-bit prime stays below the cap.
TEST(CheckOrthogonalModular, DegreeBoundsAndExponents) {
  ModularOptions options;
  options.points = 1;
  options.prime_bits = 70;
  const ModularOrthogonality result = check_orthogonal_modular(identity_function(0), options);
  ASSERT_TRUE(result.all_hold());
  ASSERT_GE(result.prime_bits, 70u);
  ASSERT_LT(result.prime_bits, 100u + 1 + 3);
  EXPECT_EQ(result.claims[0].degree_bound, 4u);  // n = 0 counts as 1
  EXPECT_EQ(result.claims[1].degree_bound, 6u);
  EXPECT_EQ(result.claims[0].probability_exponent, result.prime_bits - 1 - 2);
  EXPECT_EQ(result.claims[1].probability_exponent, result.prime_bits - 1 - 3);

  options.points = 2;  // 2 * (bits - 3) is over the cap
  const ModularOrthogonality capped = check_orthogonal_modular(identity_function(1), options);
  EXPECT_EQ(capped.claims[0].probability_exponent, 100u);
  EXPECT_EQ(capped.claims[1].probability_exponent, 100u);
}

TEST(CheckOrthogonalModular, ALargerDegreeLowersTheExponentByItsLog) {
  // d = 4 * 2^40 = 2^42 and 6 * 2^40, just under 2^43.
  ModularOptions options;
  options.points = 1;
  options.prime_bits = 70;
  const ModularOrthogonality result =
      check_orthogonal_modular(identity_function(std::uint64_t{1} << 40), options);
  ASSERT_TRUE(result.all_hold());
  EXPECT_EQ(result.claims[0].degree_bound, std::uint64_t{1} << 42);
  EXPECT_EQ(result.claims[1].degree_bound, 6 * (std::uint64_t{1} << 40));
  EXPECT_EQ(result.claims[0].probability_exponent, result.prime_bits - 1 - 42);
  EXPECT_EQ(result.claims[1].probability_exponent, result.prime_bits - 1 - 43);
}

// Regression: 4n and 6n overflowed for n = 2^62 and claimed the strongest
// exponent from a wrapped-around degree bound of 0. An overflowing bound is
// no bound: the exponent is 0, whatever the points say.
TEST(CheckOrthogonalModular, AnOverflowingDegreeBoundClaimsNothing) {
  ModularOptions options;
  options.points = 1;
  const ModularOrthogonality result =
      check_orthogonal_modular(identity_function(std::uint64_t{1} << 62), options);
  ASSERT_TRUE(result.all_hold());
  EXPECT_EQ(result.claims[0].degree_bound, UINT64_MAX);
  EXPECT_EQ(result.claims[1].degree_bound, UINT64_MAX);
  EXPECT_EQ(result.claims[0].probability_exponent, 0u);
  EXPECT_EQ(result.claims[1].probability_exponent, 0u);
}

}  // namespace
}  // namespace dc::methods

// Exact vectors on the unit sphere: the axes, dot, cross and triple products,
// and rotation by the right-hand rule; every equality is shown by the normal
// form (the difference simplifies to exactly 0).

#include <stdexcept>

#include <gtest/gtest.h>

#include "sphere/vector.hpp"
#include "trig/normal_form.hpp"
#include "trig/outside_fragment.hpp"

namespace dc::sphere {
namespace {

using GiNaC::ex;

const GiNaC::symbol t("t"), s("s"), u("u");

bool equal(const ex& a, const ex& b) {
  trig::Budget budget;
  return trig::simplify(a - b, budget).is_zero();
}

bool equal(const Vector& a, const Vector& b) {
  return equal(a[0], b[0]) && equal(a[1], b[1]) && equal(a[2], b[2]);
}

TEST(SphereVector, UnitAxes) {
  EXPECT_TRUE(equal(unit_axis('x'), Vector{1, 0, 0}));
  EXPECT_TRUE(equal(unit_axis('y'), Vector{0, 1, 0}));
  EXPECT_TRUE(equal(unit_axis('z'), Vector{0, 0, 1}));
  EXPECT_THROW((void)unit_axis('w'), std::invalid_argument);
  EXPECT_THROW((void)unit_axis('X'), std::invalid_argument);
}

TEST(SphereVector, TheAxesAreARightHandedOrthonormalBasis) {
  trig::Budget budget;
  const Vector x = unit_axis('x'), y = unit_axis('y'), z = unit_axis('z');
  EXPECT_TRUE(dot(x, x, budget).is_equal(1));
  EXPECT_TRUE(dot(x, y, budget).is_zero());
  EXPECT_TRUE(equal(cross(x, y, budget), z));
  EXPECT_TRUE(equal(cross(y, z, budget), x));
  EXPECT_TRUE(equal(cross(z, x, budget), y));
  EXPECT_TRUE(triple(x, y, z, budget).is_equal(1));
  EXPECT_TRUE(triple(y, x, z, budget).is_equal(-1));
}

TEST(SphereVector, RotationFollowsTheRightHandRule) {
  trig::Budget budget;
  const Vector x = unit_axis('x'), y = unit_axis('y'), z = unit_axis('z');
  EXPECT_TRUE(equal(rotate(x, z, t, budget), Vector{GiNaC::cos(t), GiNaC::sin(t), 0}));
  EXPECT_TRUE(equal(rotate(y, x, t, budget), Vector{0, GiNaC::cos(t), GiNaC::sin(t)}));
  EXPECT_TRUE(equal(rotate(z, y, t, budget), Vector{GiNaC::sin(t), 0, GiNaC::cos(t)}));
  EXPECT_TRUE(equal(rotate(x, z, GiNaC::Pi / 2, budget), y));
  // Not clockwise: the turn's sense is part of the contract.
  EXPECT_FALSE(equal(rotate(x, z, t, budget), Vector{GiNaC::cos(t), -GiNaC::sin(t), 0}));
}

TEST(SphereVector, RotationIsAnIsometryThatFixesItsAxis) {
  trig::Budget budget;
  const Vector z = unit_axis('z');
  const Vector k = rotate(unit_axis('x'), z, s, budget);  // a unit axis in the xy plane
  const Vector v = rotate(rotate(z, unit_axis('y'), u, budget), z, s / 3, budget);
  const Vector turned = rotate(v, k, t, budget);
  EXPECT_TRUE(equal(dot(turned, turned, budget), 1));
  EXPECT_TRUE(equal(dot(turned, k, budget), dot(v, k, budget)));
  EXPECT_TRUE(equal(rotate(k, k, t, budget), k));
  EXPECT_TRUE(equal(rotate(turned, k, -t, budget), v));
}

TEST(SphereVector, CrossAndTripleProducts) {
  trig::Budget budget;
  const Vector z = unit_axis('z');
  const Vector a = rotate(unit_axis('x'), z, s, budget);
  const Vector b = rotate(unit_axis('x'), z, t, budget);
  const Vector c = rotate(a, unit_axis('y'), u, budget);
  const Vector ab = cross(a, b, budget), ba = cross(b, a, budget);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(equal(ab[i], -ba[i]));
  EXPECT_TRUE(equal(cross(c, c, budget), Vector{0, 0, 0}));
  // a x b = sin(t - s) z for unit vectors of the xy plane.
  EXPECT_TRUE(equal(ab, Vector{0, 0, GiNaC::sin(t - s)}));
  // Points on one great circle (the equator) are coplanar with the centre.
  EXPECT_TRUE(triple(a, b, rotate(a, z, u, budget), budget).is_zero());
  EXPECT_TRUE(equal(triple(a, b, c, budget), dot(c, ab, budget)));
}

TEST(SphereVector, HardInputIsRefusedNotApproximated) {
  trig::Budget tiny(3);
  EXPECT_THROW((void)rotate(unit_axis('x'), unit_axis('z'), t, tiny), trig::BudgetExceeded);
  trig::Budget budget;
  EXPECT_THROW((void)rotate(unit_axis('x'), unit_axis('z'), t * t, budget), trig::OutsideFragment);
}

}  // namespace
}  // namespace dc::sphere

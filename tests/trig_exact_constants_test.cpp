// Exact sin and cos at multiples of 15 degrees: the known values, and the
// identities every multiple must satisfy exactly in Q(sqrt 2, sqrt 3).

#include <cln/integer.h>
#include <gtest/gtest.h>

#include "trig/exact_constants.hpp"

namespace dc::trig {
namespace {

Surd root(long n) { return Surd::square_root(cln::cl_RA(n)); }
Surd rational(long p, long q) { return Surd(cln::cl_RA(p) / q); }
Surd cos_at(long j) { return cos_pi_twelfths(cln::cl_I(j)); }
Surd sin_at(long j) { return sin_pi_twelfths(cln::cl_I(j)); }

TEST(TrigExactConstants, FirstQuadrantValues) {
  EXPECT_EQ(cos_at(0), Surd(1));
  EXPECT_EQ(cos_at(1), (root(6) + root(2)) * rational(1, 4));  // 15 degrees
  EXPECT_EQ(cos_at(2), root(3) * rational(1, 2));              // 30
  EXPECT_EQ(cos_at(3), root(2) * rational(1, 2));              // 45
  EXPECT_EQ(cos_at(4), rational(1, 2));                        // 60
  EXPECT_EQ(cos_at(5), (root(6) - root(2)) * rational(1, 4));  // 75
  EXPECT_TRUE(cos_at(6).is_zero());                            // 90
  EXPECT_EQ(sin_at(2), rational(1, 2));
  EXPECT_EQ(sin_at(6), Surd(1));
  EXPECT_TRUE(sin_at(0).is_zero());
}

TEST(TrigExactConstants, OtherQuadrantsByTheirSigns) {
  EXPECT_EQ(cos_at(12), Surd(-1));                   // 180 degrees
  EXPECT_EQ(cos_at(8), rational(-1, 2));             // 120
  EXPECT_EQ(sin_at(18), Surd(-1));                   // 270
  EXPECT_EQ(sin_at(-2), rational(-1, 2));            // -30
  EXPECT_EQ(cos_at(-9), -root(2) * rational(1, 2));  // -135
  // 10^24 = 16 (mod 24): 240 degrees.
  EXPECT_EQ(cos_pi_twelfths(cln::expt_pos(cln::cl_I(10), 24)), rational(-1, 2));
  EXPECT_EQ(sin_pi_twelfths(cln::expt_pos(cln::cl_I(10), 24)), -root(3) * rational(1, 2));
}

TEST(TrigExactConstants, PythagorasSymmetryAndPeriodAtEveryMultiple) {
  for (long j = -30; j <= 30; ++j) {
    EXPECT_EQ(cos_at(j) * cos_at(j) + sin_at(j) * sin_at(j), Surd(1)) << j;
    EXPECT_EQ(cos_at(-j), cos_at(j)) << j;
    EXPECT_EQ(sin_at(-j), -sin_at(j)) << j;
    EXPECT_EQ(cos_at(j + 24), cos_at(j)) << j;
    EXPECT_EQ(sin_at(j + 24), sin_at(j)) << j;
    EXPECT_EQ(cos_at(j + 12), -cos_at(j)) << j;
  }
}

TEST(TrigExactConstants, AdditionFormulasHoldForEveryPair) {
  for (long a = 0; a < 24; ++a) {
    for (long b = 0; b < 24; ++b) {
      EXPECT_EQ(cos_at(a + b), cos_at(a) * cos_at(b) - sin_at(a) * sin_at(b)) << a << " " << b;
      EXPECT_EQ(sin_at(a + b), sin_at(a) * cos_at(b) + cos_at(a) * sin_at(b)) << a << " " << b;
    }
  }
}

}  // namespace
}  // namespace dc::trig

// Angle arguments read as rational-linear forms in the symbols and pi, and
// the variable layout of a normal form: by name, whatever the scan order.

#include <gtest/gtest.h>

#include "trig/angles.hpp"
#include "trig/internal_error.hpp"
#include "trig/outside_fragment.hpp"

namespace dc::trig {
namespace {

using GiNaC::ex;

const GiNaC::symbol x("x"), y("y"), z("z"), w("w");

TEST(TrigAngles, ReadsRationalLinearAngles) {
  const LinearAngle a = linear_angle(x / 2 + GiNaC::Pi / 3);
  ASSERT_EQ(a.terms.size(), 1u);
  EXPECT_TRUE(a.terms[0].first.is_equal(x));
  EXPECT_EQ(a.terms[0].second, cln::cl_RA(1) / 2);
  EXPECT_EQ(a.pi_multiple, cln::cl_RA(1) / 3);
  // Terms in name order, whatever GiNaC's order.
  const LinearAngle b = linear_angle(2 * y + x - 3 * GiNaC::Pi / 4);
  ASSERT_EQ(b.terms.size(), 2u);
  EXPECT_EQ(b.terms[0].first.get_name(), "x");
  EXPECT_EQ(b.terms[1].first.get_name(), "y");
  EXPECT_EQ(b.terms[1].second, 2);
  EXPECT_EQ(b.pi_multiple, cln::cl_RA(-3) / 4);
  const LinearAngle c = linear_angle(GiNaC::Pi / 12);
  EXPECT_TRUE(c.terms.empty());
  EXPECT_EQ(c.pi_multiple, cln::cl_RA(1) / 12);
  EXPECT_EQ(linear_angle(-5 * x * GiNaC::numeric(1, 7)).terms.at(0).second, cln::cl_RA(-5) / 7);
}

TEST(TrigAngles, RefusesWhatIsNotRationalLinear) {
  const ex refused[] = {GiNaC::pow(x, 2),
                        GiNaC::sqrt(ex(2)) * x,
                        x * y,
                        GiNaC::sin(x),
                        ex(3),  // radians
                        x + 1,
                        GiNaC::numeric(0.5) * x,
                        GiNaC::I * x,
                        GiNaC::Pi * x};
  for (const ex& e : refused) EXPECT_THROW((void)linear_angle(e), OutsideFragment) << e;
}

TEST(TrigAngles, LayoutIsByNameWhateverTheScanOrder) {
  const ex first = GiNaC::sin(x / 2) + GiNaC::cos(x / 3) * y;
  const ex second = GiNaC::tan(z) + GiNaC::Pi + GiNaC::pow(w, 2);
  AngleBasis forward, backward;
  forward.scan(first);
  forward.scan(second);
  backward.scan(second);
  backward.scan(first);
  for (const AngleBasis* basis : {&forward, &backward}) {
    ASSERT_EQ(basis->angles().size(), 2u);
    EXPECT_TRUE(basis->angles()[0].symbol.is_equal(x));
    EXPECT_EQ(basis->angles()[0].divisor, 6);  // x/2 and x/3 are multiples of x/6
    EXPECT_TRUE(basis->angles()[1].symbol.is_equal(z));
    EXPECT_EQ(basis->angles()[1].divisor, 1);
    ASSERT_EQ(basis->free_variables().size(), 3u);  // bare symbols by name, then pi
    EXPECT_TRUE(basis->free_variables()[0].is_equal(w));
    EXPECT_TRUE(basis->free_variables()[1].is_equal(y));
    EXPECT_TRUE(basis->free_variables()[2].is_equal(GiNaC::Pi));
    EXPECT_EQ(basis->ring(), (PolyRing{2, 3}));
    EXPECT_EQ(basis->angle_slot(z), 1u);
    EXPECT_EQ(basis->free_slot(GiNaC::Pi), 2u);
    EXPECT_EQ(basis->free_slot(y), 1u);
  }
}

TEST(TrigAngles, ASymbolMayBeBothAnAngleAndBare) {
  AngleBasis basis;
  basis.scan(GiNaC::sin(x) + x);
  EXPECT_EQ(basis.ring(), (PolyRing{1, 1}));
  EXPECT_EQ(basis.angle_slot(x), 0u);
  EXPECT_EQ(basis.free_slot(x), 0u);
}

TEST(TrigAngles, MistakesAreRefused) {
  AngleBasis basis;
  basis.scan(GiNaC::sin(x));
  EXPECT_THROW((void)basis.angle_slot(y), InternalError);
  EXPECT_THROW((void)basis.free_slot(y), InternalError);
  AngleBasis nonlinear;
  EXPECT_THROW(nonlinear.scan(1 + GiNaC::cos(x * y)), OutsideFragment);
  // Two different symbols of one name would make x - x nonzero.
  const GiNaC::symbol other_x("x");
  AngleBasis twins;
  EXPECT_THROW(twins.scan(GiNaC::sin(x) + GiNaC::cos(other_x)), InternalError);
}

TEST(TrigAngles, PolynomialsConvertBackOverTheBaseAngles) {
  AngleBasis basis;
  basis.scan(GiNaC::sin(x / 2) * y + GiNaC::cos(x / 3) + GiNaC::sin(z));
  const PolyRing ring = basis.ring();
  Monomial m(ring.slots(), 0);
  m[basis.angle_slot(x)] = 2u << 1;         // cos(x/6)^2
  m[basis.angle_slot(z)] = 1u;              // sin(z)
  m[ring.angles + basis.free_slot(y)] = 3;  // y^3
  TrigPoly p(ring);
  p.add_term(m, Surd(-4));
  p += TrigPoly::constant(ring, Surd::square_root(2));
  const ex expected =
      -4 * GiNaC::pow(GiNaC::cos(x / 6), 2) * GiNaC::sin(z) * GiNaC::pow(y, 3) + GiNaC::sqrt(ex(2));
  EXPECT_TRUE((basis.to_ex(p) - expected).is_zero()) << basis.to_ex(p);
  EXPECT_TRUE(basis.to_ex(TrigPoly(ring)).is_zero());
}

}  // namespace
}  // namespace dc::trig

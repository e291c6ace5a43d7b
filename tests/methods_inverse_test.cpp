// Tests of methods::derive_inverse: the paper's formulas exactly as the
// literature writes them, and for all 24 conventions (passive and active)
// the formulas applied with std::asin/std::atan2 to R evaluated numerically at
// random angles of the domain give the angles back to 1e-9, as do the
// gimbal-lock formulas at the ends of the middle angle's range. This is a
// numeric test of numeric formulas; every verdict here is the kernel's.

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "expr/symbol_table.hpp"
#include "methods/conventions.hpp"
#include "methods/inverse.hpp"
#include "methods/rotation.hpp"

namespace dc::methods {
namespace {

using GiNaC::ex;

struct Convention3 {
  std::string sequence;
  Convention convention;
  bool active;
};

std::string name_of(const Convention3& c) {
  return c.sequence + " " + convention_name(c.convention) + (c.active ? " active" : " passive");
}

struct InverseSetup {
  expr::SymbolTable symbols;
  std::array<GiNaC::symbol, 3> angles{symbols.declare("a"), symbols.declare("b"),
                                      symbols.declare("c")};
  Matrix3 r;
  InverseFormulas formulas;

  explicit InverseSetup(const Convention3& c) {
    trig::Budget budget;
    const auto axes = parse_sequence(c.sequence);
    r = rotation_matrix(axes, {angles[0], angles[1], angles[2]}, c.convention, budget);
    if (c.active) r = transpose(r);
    formulas = derive_inverse(r, angles, sequence_kind(axes), {});
  }

  NumericMatrix evaluate(const std::array<double, 3>& values) const {
    GiNaC::exmap at;
    for (std::size_t k = 0; k < 3; ++k) at[angles[k]] = GiNaC::numeric(values[k]);
    NumericMatrix m{};
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        m[i][j] = GiNaC::ex_to<GiNaC::numeric>(r[i][j].subs(at).evalf()).to_double();
      }
    }
    return m;
  }
};

std::vector<Convention3> all_conventions() {
  std::vector<Convention3> all;
  for (const auto s : three_axis_sequences()) {
    for (const Convention c : {Convention::intrinsic, Convention::extrinsic}) {
      for (const bool active : {false, true}) all.push_back({std::string(s), c, active});
    }
  }
  return all;
}

double wrapped(double radians) { return std::remainder(radians, 2 * std::numbers::pi); }

TEST(Inverse, ThePapersFormulas) {
  expr::SymbolTable symbols;
  const std::array<GiNaC::symbol, 3> angles{symbols.declare("omega"), symbols.declare("phi"),
                                            symbols.declare("kappa")};
  trig::Budget budget;
  const Matrix3 r = rotation_matrix(parse_sequence("xyz"), {angles[0], angles[1], angles[2]},
                                    Convention::intrinsic, budget);
  const InverseFormulas f = derive_inverse(r, angles, SequenceKind::tait_bryan, {});
  std::vector<std::string> lines;
  for (const auto& a : f.recovery) lines.push_back(f.names[a.rotation] + " = " + formula_text(a));
  EXPECT_EQ(lines, (std::vector<std::string>{"phi = asin(a31)", "omega = atan2(-a32, a33)",
                                             "kappa = atan2(-a21, a11)"}));
  EXPECT_EQ(middle_domain(f), "-90deg < phi < 90deg");
  ASSERT_EQ(f.gimbal.size(), 2u);
  EXPECT_EQ(gimbal_condition(f, f.gimbal[0]), "phi = 90deg");
  EXPECT_EQ(gimbal_combination(f, f.gimbal[0]), "omega + kappa");
  EXPECT_EQ(gimbal_condition(f, f.gimbal[1]), "phi = -90deg");
  EXPECT_EQ(gimbal_combination(f, f.gimbal[1]), "omega - kappa");
  ASSERT_EQ(f.structure.claims().size(), 5u);
  EXPECT_EQ(f.structure.claims()[0]->statement(), "a31");
  EXPECT_TRUE(f.all_proved());
}

TEST(Inverse, ZxzFormulasUseAcosOfA33) {
  expr::SymbolTable symbols;
  const std::array<GiNaC::symbol, 3> angles{symbols.declare("phi"), symbols.declare("theta"),
                                            symbols.declare("psi")};
  trig::Budget budget;
  const Matrix3 r = rotation_matrix(parse_sequence("zxz"), {angles[0], angles[1], angles[2]},
                                    Convention::intrinsic, budget);
  const InverseFormulas f = derive_inverse(r, angles, SequenceKind::proper_euler, {});
  std::vector<std::string> lines;
  for (const auto& a : f.recovery) lines.push_back(f.names[a.rotation] + " = " + formula_text(a));
  // a31 = sin(theta) sin(phi), a32 = -sin(theta) cos(phi); a13 = sin(psi)
  // sin(theta), a23 = cos(psi) sin(theta) (Goldstein's A).
  EXPECT_EQ(lines, (std::vector<std::string>{"theta = acos(a33)", "phi = atan2(a31, -a32)",
                                             "psi = atan2(a13, a23)"}));
  EXPECT_EQ(middle_domain(f), "0deg < theta < 180deg");
  EXPECT_EQ(gimbal_combination(f, f.gimbal[0]), "phi + psi");
  EXPECT_EQ(gimbal_combination(f, f.gimbal[1]), "phi - psi");
  EXPECT_TRUE(f.all_proved());
}

class InverseOnRandomRotations : public ::testing::TestWithParam<Convention3> {};

TEST_P(InverseOnRandomRotations, RecoverTheAnglesToOneInTenToTheNine) {
  const InverseSetup s(GetParam());
  EXPECT_TRUE(s.formulas.all_proved());
  const bool tait_bryan = s.formulas.kind == SequenceKind::tait_bryan;
  const double degree = std::numbers::pi / 180;
  std::mt19937 random(1963);
  std::uniform_real_distribution<double> outer(-179 * degree, 179 * degree);
  std::uniform_real_distribution<double> middle(tait_bryan ? -89 * degree : 1 * degree,
                                                tait_bryan ? 89 * degree : 179 * degree);
  for (int trial = 0; trial < 40; ++trial) {
    const std::array<double, 3> angles{outer(random), middle(random), outer(random)};
    const auto recovered = recover_angles(s.formulas, s.evaluate(angles));
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_NEAR(recovered[k], angles[k], 1e-9) << "angle " << k << " at trial " << trial;
    }
  }
}

TEST_P(InverseOnRandomRotations, GimbalLockGivesTheCombination) {
  const InverseSetup s(GetParam());
  ASSERT_EQ(s.formulas.gimbal.size(), 2u);
  std::mt19937 random(1962);
  std::uniform_real_distribution<double> outer(-std::numbers::pi, std::numbers::pi);
  for (const auto& g : s.formulas.gimbal) {
    const double at = GiNaC::ex_to<GiNaC::numeric>(g.middle_value.evalf()).to_double();
    for (int trial = 0; trial < 10; ++trial) {
      const std::array<double, 3> angles{outer(random), at, outer(random)};
      const double combination = angles[0] + g.sign_of_last * angles[2];
      EXPECT_NEAR(wrapped(recover_combination(g, s.evaluate(angles)) - combination), 0, 1e-9)
          << gimbal_condition(s.formulas, g);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllConventions, InverseOnRandomRotations,
                         ::testing::ValuesIn(all_conventions()),
                         [](const ::testing::TestParamInfo<Convention3>& case_info) {
                           std::string name = name_of(case_info.param);
                           for (char& c : name)
                             if (c == ' ') c = '_';
                           return name;
                         });

TEST(Inverse, RefusesOtherSequences) {
  expr::SymbolTable symbols;
  const std::array<GiNaC::symbol, 3> angles{symbols.declare("a"), symbols.declare("b"),
                                            symbols.declare("c")};
  trig::Budget budget;
  const Matrix3 r = rotation_matrix(parse_sequence("xxy"), {angles[0], angles[1], angles[2]},
                                    Convention::intrinsic, budget);
  EXPECT_EQ(sequence_kind(parse_sequence("xxy")), SequenceKind::other);
  EXPECT_EQ(sequence_kind(parse_sequence("xy")), SequenceKind::other);
  EXPECT_THROW((void)derive_inverse(r, angles, SequenceKind::other, {}), std::invalid_argument);
}

}  // namespace
}  // namespace dc::methods

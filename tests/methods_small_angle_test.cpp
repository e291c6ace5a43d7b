// Tests of methods::first_order: the paper's matrix for small angles is the
// identity plus the skew matrix of the angles, the kernel proves it agrees
// with R to first order, and a wrong first-order matrix fails that check.

#include <array>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "expr/parser.hpp"
#include "expr/symbol_table.hpp"
#include "methods/rotation.hpp"
#include "methods/small_angle.hpp"
#include "trig/verdict.hpp"

namespace dc::methods {
namespace {

using GiNaC::ex;

struct Angles {
  expr::SymbolTable symbols;
  std::vector<GiNaC::symbol> all;
  explicit Angles(const std::vector<std::string>& names) {
    for (const auto& n : names) all.push_back(symbols.declare(n));
  }
  Matrix3 matrix(const std::string& sequence, Convention c) {
    trig::Budget budget;
    return rotation_matrix(parse_sequence(sequence), std::vector<ex>(all.begin(), all.end()), c,
                           budget);
  }
  ex parse(const std::string& text) { return expr::parse_expression(text, symbols); }
};

void expect_exactly(const Matrix3& m, const std::array<const char*, 9>& expected, Angles& a) {
  for (std::size_t k = 0; k < 9; ++k) {
    EXPECT_TRUE((m[k / 3][k % 3] - a.parse(expected[k])).expand().is_zero())
        << "a" << k / 3 + 1 << k % 3 + 1 << " = " << m[k / 3][k % 3];
  }
}

TEST(FirstOrder, ThePapersMatrixIsTheIdentityPlusTheSkewMatrixOfTheAngles) {
  Angles a({"omega", "phi", "kappa"});
  const Matrix3 r = a.matrix("xyz", Convention::intrinsic);
  const Matrix3 r1 = first_order(r, a.all);
  expect_exactly(r1, {"1", "kappa", "-phi", "-kappa", "1", "omega", "phi", "-omega", "1"}, a);
  const MatrixClaims check = prove_first_order(r, r1, a.all, {});
  ASSERT_EQ(check.claims().size(), 36u);
  EXPECT_EQ(check.claims()[0]->statement(), "(R1 - R)_11 = 0 at zero angles");
  EXPECT_EQ(check.claims()[9]->statement(), "d(R1 - R)_11/domega = 0 at zero angles");
  EXPECT_TRUE(check.all_proved());
}

// The bug: the command paired group names with claims by position, assuming
// groups of nine. Each group now carries its own statement and entries.
TEST(FirstOrder, ClaimsComeInNamedGroupsOneForTheValueAndOnePerAngle) {
  Angles a({"omega", "phi"});
  const Matrix3 r = a.matrix("xy", Convention::intrinsic);
  const MatrixClaims check = prove_first_order(r, first_order(r, a.all), a.all, {});
  std::vector<std::string> statements;
  for (const auto& g : check.groups()) {
    statements.push_back(g.statement());
    EXPECT_EQ(g.claims().size(), 9u) << g.statement();
    EXPECT_EQ(g.verdict(), trig::Verdict::proved) << g.statement();
  }
  EXPECT_EQ(statements, (std::vector<std::string>{"R1 = R at zero angles",
                                                  "dR1/domega = dR/domega at zero angles",
                                                  "dR1/dphi = dR/dphi at zero angles"}));
  EXPECT_EQ(check.groups()[2].claims()[0].statement(), "d(R1 - R)_11/dphi = 0 at zero angles");
}

TEST(FirstOrder, ProperEulerAnglesMergeForSmallAngles) {
  // For small angles z-x-z turns about z by phi + psi: the two cannot be
  // told apart to first order.
  Angles a({"phi", "theta", "psi"});
  const Matrix3 r = a.matrix("zxz", Convention::intrinsic);
  const Matrix3 r1 = first_order(r, a.all);
  expect_exactly(r1, {"1", "phi + psi", "0", "-phi - psi", "1", "theta", "0", "-theta", "1"}, a);
  EXPECT_TRUE(prove_first_order(r, r1, a.all, {}).all_proved());
}

TEST(FirstOrder, AWrongFirstOrderMatrixFailsTheCheck) {
  Angles a({"omega", "phi", "kappa"});
  const Matrix3 r = a.matrix("xyz", Convention::intrinsic);
  Matrix3 r1 = first_order(r, a.all);
  r1[0][2] = a.parse("phi");  // the sign of a13 lost
  const MatrixClaims check = prove_first_order(r, r1, a.all, {});
  EXPECT_FALSE(check.all_proved());
  std::size_t refuted = 0;
  for (const auto* c : check.claims()) {
    if (c->verdict() != trig::Verdict::proved) {
      ++refuted;
      EXPECT_EQ(c->verdict(), trig::Verdict::refuted);
      EXPECT_EQ(c->statement(), "d(R1 - R)_13/dphi = 0 at zero angles");
    }
  }
  EXPECT_EQ(refuted, 1u);
  // The group the claim belongs to says so, by its own statement.
  ASSERT_EQ(check.groups().size(), 4u);
  EXPECT_EQ(check.groups()[2].statement(), "dR1/dphi = dR/dphi at zero angles");
  EXPECT_EQ(check.groups()[2].verdict(), trig::Verdict::refuted);
  EXPECT_EQ(check.groups()[1].verdict(), trig::Verdict::proved);
  EXPECT_EQ(check.verdict(), trig::Verdict::refuted);
}

TEST(FirstOrder, RefusesEntriesNotOverTheBareAngles) {
  Angles a({"x"});
  Matrix3 m;
  for (auto& row : m)
    for (auto& e : row) e = 0;
  m[0][0] = a.parse("sin(2*x)");
  EXPECT_THROW((void)first_order(m, a.all), std::invalid_argument);
}

}  // namespace
}  // namespace dc::methods

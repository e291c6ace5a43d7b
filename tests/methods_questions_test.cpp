// Tests of methods/questions: which decided claims answer which question,
// each question's verdict by trig::combine.

#include <array>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "expr/symbol_table.hpp"
#include "methods/conventions.hpp"
#include "methods/inverse.hpp"
#include "methods/matrix_claims.hpp"
#include "methods/questions.hpp"
#include "methods/rotation.hpp"
#include "trig/budget.hpp"
#include "trig/decide.hpp"

namespace dc::methods {
namespace {

MatrixClaims two_groups() {
  const GiNaC::symbol x("x");
  std::vector<IdentityGroup> groups{
      {"all true",
       {{"sin^2 + cos^2 = 1", GiNaC::pow(GiNaC::sin(x), 2) + GiNaC::pow(GiNaC::cos(x), 2), 1},
        {"x = x", x, x}}},
      {"one false",
       {{"sin = sin", GiNaC::sin(x), GiNaC::sin(x)}, {"sin = cos", GiNaC::sin(x), GiNaC::cos(x)}}}};
  return decide_claims(std::move(groups), trig::DecideOptions{});
}

TEST(Questions, AGroupIsOneQuestionWithTheCombinedVerdict) {
  const MatrixClaims claims = two_groups();
  const std::vector<Question> questions = group_questions(claims);
  ASSERT_EQ(questions.size(), 2u);
  EXPECT_EQ(questions[0].statement, "all true");
  EXPECT_EQ(questions[0].claims.size(), 2u);
  EXPECT_EQ(questions[0].verdict(), trig::Verdict::proved);
  EXPECT_EQ(questions[1].verdict(), trig::Verdict::refuted);
  EXPECT_EQ(proved_questions(questions), 1u);
}

TEST(Questions, EachClaimIsItsOwnQuestion) {
  const MatrixClaims claims = two_groups();
  const std::vector<Question> questions = claim_questions(claims);
  ASSERT_EQ(questions.size(), 4u);
  EXPECT_EQ(questions[3].statement, "sin = cos");
  EXPECT_EQ(proved_questions(questions), 3u);
}

TEST(Questions, NoClaimsIsUnproved) {
  EXPECT_EQ((Question{"empty", {}}).verdict(), trig::Verdict::unproved);
}

TEST(Questions, InverseFormulasCountEachEntryAndEachInvarianceOnce) {
  expr::SymbolTable symbols;
  const std::array<GiNaC::symbol, 3> angles{symbols.declare("omega"), symbols.declare("phi"),
                                            symbols.declare("kappa")};
  trig::Budget budget;
  const Matrix3 r = rotation_matrix(parse_sequence("xyz"), {angles[0], angles[1], angles[2]},
                                    Convention::intrinsic, budget);
  const InverseFormulas f = derive_inverse(r, angles, SequenceKind::tait_bryan, {});
  const std::vector<Question> questions = inverse_questions(f);
  // Five structure entries, then per gimbal case two entries and one invariance.
  ASSERT_EQ(f.gimbal.size(), 2u);
  ASSERT_EQ(questions.size(), f.structure.claims().size() + 2 * 3);
  EXPECT_EQ(questions.back().claims.size(), 9u);
  EXPECT_EQ(proved_questions(questions), questions.size());
}

}  // namespace
}  // namespace dc::methods

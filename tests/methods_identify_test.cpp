// Tests of methods::identify: the paper's table, its transpose and the z-x-z
// table are named with every convention that gives them (and no other), a
// table with a wrong sign or a scale factor is refused with the entries that
// disagree, and the exact pre-filter never hides a true match.

#include <array>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "expr/parser.hpp"
#include "expr/symbol_table.hpp"
#include "methods/identify.hpp"
#include "methods/rotation.hpp"
#include "support/paper_formulas.hpp"
#include "trig/verdict.hpp"

namespace dc::methods {
namespace {

using GiNaC::ex;

// Goldstein's z-x-z matrix A (x-convention) in phi, theta, psi, typed in.
const std::array<std::string, 9> goldstein{"cos(psi)*cos(phi) - cos(theta)*sin(phi)*sin(psi)",
                                           "cos(psi)*sin(phi) + cos(theta)*cos(phi)*sin(psi)",
                                           "sin(psi)*sin(theta)",
                                           "-sin(psi)*cos(phi) - cos(theta)*sin(phi)*cos(psi)",
                                           "-sin(psi)*sin(phi) + cos(theta)*cos(phi)*cos(psi)",
                                           "cos(psi)*sin(theta)",
                                           "sin(theta)*sin(phi)",
                                           "-sin(theta)*cos(phi)",
                                           "cos(theta)"};

struct Table {
  expr::SymbolTable symbols;
  std::array<GiNaC::symbol, 3> angles;
  Matrix3 matrix;
};

Table table(const std::array<std::string, 3>& names, const std::array<std::string, 9>& entries,
            bool transposed = false) {
  Table t;
  for (std::size_t k = 0; k < 3; ++k) t.angles[k] = t.symbols.declare(names[k]);
  for (std::size_t k = 0; k < 9; ++k) {
    const std::size_t i = k / 3, j = k % 3;
    (transposed ? t.matrix[j][i] : t.matrix[i][j]) = expr::parse_expression(entries[k], t.symbols);
  }
  return t;
}

// "xyz intrinsic passive omega,phi,kappa -" style summary of each match.
std::vector<std::string> summary(const Identification& id, const Table& t) {
  std::vector<std::string> lines;
  for (const auto& m : id.matches) {
    EXPECT_TRUE(m.all_proved());
    std::string line = m.candidate.sequence + " " + convention_name(m.candidate.convention) +
                       (m.candidate.transposed ? " transposed" : " passive");
    for (std::size_t k = 0; k < 3; ++k) {
      line += std::string(k == 0 ? " " : ",") + (m.candidate.negated[k] ? "-" : "") +
              t.angles[m.candidate.angle_of[k]].get_name();
    }
    lines.push_back(line);
  }
  return lines;
}

Identification run(const Table& t, bool negated = true) {
  IdentifyOptions options;
  options.negated_angles = negated;
  return identify(t.matrix, t.angles, options);
}

TEST(Identify, CandidatesCoverEveryConventionOrderAndSign) {
  EXPECT_EQ(candidate_order(true).size(), 24u * 2u * 6u * 8u);
  EXPECT_EQ(candidate_order(false).size(), 24u * 2u * 6u);
  const auto first = candidate_order(true).front();
  EXPECT_EQ(first.sequence, "xyz");
  EXPECT_EQ(first.convention, Convention::intrinsic);
  EXPECT_FALSE(first.transposed);
  EXPECT_EQ(first.negations(), 0u);
}

TEST(Identify, NamesThePapersTableWithEveryConventionThatGivesIt) {
  const Table t = table({"omega", "phi", "kappa"}, test::paper_formulas);
  const Identification id = run(t);
  EXPECT_EQ(summary(id, t), (std::vector<std::string>{
                                "xyz intrinsic passive omega,phi,kappa",
                                "zyx extrinsic passive kappa,phi,omega",
                                "xyz extrinsic transposed -omega,-phi,-kappa",
                                "zyx intrinsic transposed -kappa,-phi,-omega",
                            }));
  EXPECT_FALSE(id.nearest);
  EXPECT_EQ(id.candidates_tried, 2304u);
  // Each match carries the decider's nine verdicts.
  ASSERT_EQ(id.matches[0].entries.size(), 9u);
  for (const auto& e : id.matches[0].entries) EXPECT_EQ(e.verdict.verdict(), trig::Verdict::proved);
}

TEST(Identify, NamesTheTransposeAsTheActiveMatrix) {
  const Table t = table({"omega", "phi", "kappa"}, test::paper_formulas, true);
  EXPECT_EQ(summary(run(t), t), (std::vector<std::string>{
                                    "xyz intrinsic transposed omega,phi,kappa",
                                    "zyx extrinsic transposed kappa,phi,omega",
                                    "xyz extrinsic passive -omega,-phi,-kappa",
                                    "zyx intrinsic passive -kappa,-phi,-omega",
                                }));
  EXPECT_EQ(summary(run(t, false), t), (std::vector<std::string>{
                                           "xyz intrinsic transposed omega,phi,kappa",
                                           "zyx extrinsic transposed kappa,phi,omega",
                                       }));
}

TEST(Identify, NamesZxzInAnyOrderOfTheGivenAngles) {
  // The angles listed in another order than the rotations: identify finds
  // the assignment.
  const Table t = table({"psi", "theta", "phi"}, goldstein);
  EXPECT_EQ(summary(run(t), t), (std::vector<std::string>{
                                    "zxz intrinsic passive phi,theta,psi",
                                    "zxz extrinsic passive psi,theta,phi",
                                    "zxz intrinsic transposed -psi,-theta,-phi",
                                    "zxz extrinsic transposed -phi,-theta,-psi",
                                }));
}

TEST(Identify, FindsATableWrittenWithANegatedAngle) {
  // The paper's table with omega replaced by -omega (a clockwise-positive
  // omega), written out.
  const std::array<std::string, 9> minus_omega{
      "cos(phi)*cos(kappa)",
      "cos(omega)*sin(kappa) - sin(omega)*sin(phi)*cos(kappa)",
      "-sin(omega)*sin(kappa) - cos(omega)*sin(phi)*cos(kappa)",
      "-cos(phi)*sin(kappa)",
      "cos(omega)*cos(kappa) + sin(omega)*sin(phi)*sin(kappa)",
      "-sin(omega)*cos(kappa) + cos(omega)*sin(phi)*sin(kappa)",
      "sin(phi)",
      "sin(omega)*cos(phi)",
      "cos(omega)*cos(phi)"};
  const Table t = table({"omega", "phi", "kappa"}, minus_omega);
  const auto lines = summary(run(t), t);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front(), "xyz intrinsic passive -omega,phi,kappa");
  EXPECT_TRUE(run(t, false).matches.empty());
}

// The pre-filter compares normal forms; a table written in half angles has
// other base angles and must still be found (through the slower exact path).
TEST(Identify, HalfAngleFormsAreStillMatched) {
  std::array<std::string, 9> half = test::paper_formulas;
  half[6] = "2*sin(phi/2)*cos(phi/2)";                   // sin(phi)
  half[8] = "cos(omega)*(1 - 2*sin(phi/2)^2)";           // cos(omega)*cos(phi)
  half[0] = "cos(kappa)*(cos(phi/2)^2 - sin(phi/2)^2)";  // cos(phi)*cos(kappa)
  const Table t = table({"omega", "phi", "kappa"}, half);
  const auto lines = summary(run(t, false), t);
  EXPECT_EQ(lines, (std::vector<std::string>{"xyz intrinsic passive omega,phi,kappa",
                                             "zyx extrinsic passive kappa,phi,omega"}));
}

TEST(Identify, RefusesAWrongSignAndNamesTheEntry) {
  std::array<std::string, 9> wrong = test::paper_formulas;
  wrong[7] = "sin(omega)*cos(phi)";  // a32 with the sign lost
  const Table t = table({"omega", "phi", "kappa"}, wrong);
  const Identification id = run(t);
  EXPECT_TRUE(id.matches.empty());
  ASSERT_TRUE(id.nearest);
  EXPECT_EQ(id.nearest_equal_entries, 8u);
  EXPECT_EQ(id.nearest->candidate.sequence, "xyz");
  EXPECT_EQ(id.nearest->candidate.convention, Convention::intrinsic);
  EXPECT_FALSE(id.nearest->candidate.transposed);
  std::vector<std::string> disagreeing;
  for (const auto& e : id.nearest->entries) {
    if (e.verdict.proved()) continue;
    disagreeing.push_back("a" + std::to_string(e.row + 1) + std::to_string(e.column + 1));
    EXPECT_EQ(e.verdict.verdict(), trig::Verdict::refuted);
    ASSERT_TRUE(e.verdict.counterexample());
    EXPECT_NE(e.verdict.counterexample()->left_value, e.verdict.counterexample()->right_value);
  }
  EXPECT_EQ(disagreeing, std::vector<std::string>{"a32"});
}

TEST(Identify, RefusesAScaledMatrix) {
  std::array<std::string, 9> scaled;
  for (std::size_t k = 0; k < 9; ++k) scaled[k] = "2*(" + test::paper_formulas[k] + ")";
  const Table t = table({"omega", "phi", "kappa"}, scaled);
  const Identification id = run(t);
  EXPECT_TRUE(id.matches.empty());
  ASSERT_TRUE(id.nearest);
  EXPECT_EQ(id.nearest_equal_entries, 0u);
  for (const auto& e : id.nearest->entries) EXPECT_EQ(e.verdict.verdict(), trig::Verdict::refuted);
}

TEST(Identify, AnEntryOutsideTheFragmentIsNeverProved) {
  std::array<std::string, 9> odd = test::paper_formulas;
  odd[6] = "sin(phi^2)";
  const Table t = table({"omega", "phi", "kappa"}, odd);
  const Identification id = run(t, false);
  EXPECT_TRUE(id.matches.empty());
  ASSERT_TRUE(id.nearest);
  EXPECT_EQ(id.nearest_equal_entries, 8u);
  EXPECT_EQ(id.nearest->entries[6].verdict.verdict(), trig::Verdict::unproved);
}

TEST(Identify, CandidateMatrixIsTheCandidatesRotation) {
  const Table t = table({"omega", "phi", "kappa"}, test::paper_formulas);
  const Identification id = run(t);
  trig::Budget budget;
  for (const auto& m : id.matches) {
    const Matrix3 c = candidate_matrix(m.candidate, t.angles, budget);
    for (const auto& e : m.entries) {
      EXPECT_TRUE(trig::IdentityDecider{}.decide(c[e.row][e.column], e.expected).proved());
    }
  }
}

}  // namespace
}  // namespace dc::methods

// The algebraic-substitution method (src/kernel/substitution.cpp), through
// kernel::check on one-line mutations of the shipped file: each plane
// rotation against the rotation of axes, each expanded form against the
// substitution, its coefficients against the reference, each row once.

#include <memory>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "derivation/loader.hpp"
#include "kernel/check.hpp"
#include "report/claim_message.hpp"
#include "support/derivation_mutants.hpp"
#include "trig/budget.hpp"
#include "trig/normal_form.hpp"

namespace dc::kernel {
namespace {

using ::testing::HasSubstr;

const std::string substitution = "derivations/harris-1962-substitution.toml";

CheckedDerivation check_mutant(const std::string& from, const std::string& to) {
  std::string text = test::read_source(substitution);
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return check(
      std::make_shared<derivation::Derivation>(derivation::load_text(text, "mutant.toml")));
}

const StepResult& step(const CheckedDerivation& d, const std::string& id) {
  for (const auto& s : d.steps())
    if (s.id() == id) return s;
  ADD_FAILURE() << "no step " << id;
  return d.steps().front();
}

const ClaimResult& claim(const StepResult& s, ClaimKind kind, const std::string& what = "") {
  for (const auto& c : s.claims())
    if (c.kind() == kind && c.what().find(what) != std::string::npos) return c;
  ADD_FAILURE() << "no claim '" << what << "' in step " << s.id();
  return s.claims().front();
}

bool same_by_normal_form(const GiNaC::ex& a, const GiNaC::ex& b) {
  trig::Budget budget;
  return trig::normal_form(a - b, budget).numerator.is_zero();
}

TEST(KernelSubstitution, TheShippedFileIsProvedAndItsCoefficientsAreTheMatrix) {
  const CheckedDerivation d = check_mutant("", "");
  EXPECT_EQ(d.verdict(), Verdict::proved);
  // Six plane-rotation equations, then the coverage of the nine entries.
  ASSERT_EQ(d.setup().size(), 7u);
  EXPECT_EQ(d.setup()[0].what(),
            "y1 = cos(omega)*ys + sin(omega)*zs is the rotation of axes about x by omega");
  EXPECT_EQ(d.setup()[6].verdict(), Verdict::proved);
  const auto& symbols = *d.model().symbols;
  const GiNaC::ex phi = *symbols.find("phi"), omega = *symbols.find("omega");
  const auto& row = d.matrix()[2];
  ASSERT_TRUE(row[0] && row[1] && row[2]);
  EXPECT_TRUE(same_by_normal_form(*row[0], GiNaC::sin(phi))) << *row[0];
  EXPECT_TRUE(same_by_normal_form(*row[1], -GiNaC::cos(phi) * GiNaC::sin(omega))) << *row[1];
  EXPECT_TRUE(same_by_normal_form(*row[2], GiNaC::cos(phi) * GiNaC::cos(omega))) << *row[2];
  EXPECT_EQ(claim(step(d, "z"), ClaimKind::matrix, "a32").verdict(), Verdict::proved);
}

TEST(KernelSubstitution, AWrongPlaneRotationIsRefutedWithTheRotationOfAxes) {
  const CheckedDerivation d =
      check_mutant("'ys*cos(omega) + zs*sin(omega)'", "'ys*cos(omega) - zs*sin(omega)'");
  const ClaimResult& y1 = d.setup()[0];
  EXPECT_EQ(y1.verdict(), Verdict::refuted);
  EXPECT_THAT(dc::report::claim_message(y1), HasSubstr("plane analytic geometry gives y1 = "));
  EXPECT_EQ(dc::report::suggestion_text(y1), "cos(omega)*ys + sin(omega)*zs");
  EXPECT_EQ(d.setup()[1].verdict(), Verdict::proved);
}

TEST(KernelSubstitution, AWrongCoefficientFailsTheSubstitutionAndTheReference) {
  const CheckedDerivation d = check_mutant("expanded = 'sin(phi)*xs", "expanded = 'cos(phi)*xs");
  const StepResult& z = step(d, "z");
  EXPECT_EQ(claim(z, ClaimKind::simplification).verdict(), Verdict::refuted);
  EXPECT_EQ(claim(z, ClaimKind::structure, "linear").verdict(), Verdict::proved);
  const ClaimResult& a31 = claim(z, ClaimKind::matrix, "a31");
  EXPECT_EQ(a31.verdict(), Verdict::refuted);
  EXPECT_EQ(claim(z, ClaimKind::matrix, "a32").verdict(), Verdict::proved);
}

TEST(KernelSubstitution, AFormNotLinearInTheCoordinatesIsRefuted) {
  const CheckedDerivation d = check_mutant("expanded = 'sin(phi)*xs", "expanded = 'sin(phi)*xs^2");
  const ClaimResult& linear = claim(step(d, "z"), ClaimKind::structure, "linear");
  EXPECT_EQ(linear.what(), "the expanded form is linear in xs, ys, zs");
  EXPECT_EQ(linear.verdict(), Verdict::refuted);
}

TEST(KernelSubstitution, ARowDefinedTwiceIsRefutedAndTheMissingRowNamed) {
  // The loader rejects a second `defines` of one coordinate; the kernel's
  // ledger is the second line of defence, so the model is edited after loading.
  derivation::Derivation model =
      derivation::load_text(test::read_source(substitution), "mutant.toml");
  model.substitution_steps[1].defines.text = "z";
  const CheckedDerivation d = check(std::make_shared<derivation::Derivation>(std::move(model)));
  EXPECT_EQ(claim(step(d, "z"), ClaimKind::structure, "a31 is derived once").verdict(),
            Verdict::refuted);
  const ClaimResult& coverage = d.setup().back();
  EXPECT_EQ(coverage.verdict(), Verdict::refuted);
  EXPECT_THAT(dc::report::claim_message(coverage), HasSubstr("a21, a22 and a23 are not derived"));
}

}  // namespace
}  // namespace dc::kernel

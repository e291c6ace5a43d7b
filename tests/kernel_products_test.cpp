// The matrix-product method (src/kernel/products.cpp), through kernel::check
// on one-line mutations of the shipped file: each elementary matrix against
// the passive rotation, each entry against row times column of its factors
// as stated so far, and the rotation matrix's entries against the reference.

#include <memory>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "derivation/loader.hpp"
#include "kernel/check.hpp"
#include "report/claim_message.hpp"
#include "support/derivation_mutants.hpp"

namespace dc::kernel {
namespace {

using ::testing::HasSubstr;

const std::string products = "derivations/harris-1962-matrix-product.toml";

CheckedDerivation check_mutant(const std::string& from, const std::string& to) {
  std::string text = test::read_source(products);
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

const ClaimResult& claim(const StepResult& s, ClaimKind kind) {
  for (const auto& c : s.claims())
    if (c.kind() == kind) return c;
  ADD_FAILURE() << "no claim of that kind in step " << s.id();
  return s.claims().front();
}

TEST(KernelProducts, TheShippedFileIsProvedAndStatesOnlyTheRotationMatrix) {
  const CheckedDerivation d = check_mutant("", "");
  EXPECT_EQ(d.verdict(), Verdict::proved);
  // The three elementary matrices, then the ledger's coverage.
  ASSERT_EQ(d.setup().size(), 4u);
  EXPECT_EQ(d.setup()[0].what(), "matrix omega is the rotation about x by omega");
  EXPECT_EQ(dc::report::claim_message(d.setup()[0]),
            "every entry agrees with the passive rotation of eq. (1)");
  EXPECT_EQ(d.setup()[3].kind(), ClaimKind::structure);
  EXPECT_EQ(d.setup()[3].verdict(), Verdict::proved);
  for (const auto& row : d.matrix())
    for (const auto& entry : row) EXPECT_TRUE(entry);
  // An entry of P is a step, but not an a_ij: no matrix claim.
  for (const auto& c : step(d, "p11").claims()) EXPECT_NE(c.kind(), ClaimKind::matrix);
  EXPECT_EQ(claim(step(d, "a11"), ClaimKind::matrix).verdict(), Verdict::proved);
  EXPECT_EQ(claim(step(d, "p12"), ClaimKind::instance).what(),
            "instance is row 1 of phi times column 2 of omega");
}

TEST(KernelProducts, AWrongElementaryEntryRefutesItsMatrixWithTheEntry) {
  const CheckedDerivation d =
      check_mutant("['0', 'cos(omega)', 'sin(omega)']", "['0', 'cos(omega)', 'cos(omega)']");
  const ClaimResult& omega = d.setup()[0];
  EXPECT_EQ(omega.verdict(), Verdict::refuted);
  EXPECT_EQ(dc::report::suggestion_text(omega), "sin(omega)");
  EXPECT_EQ(d.setup()[1].verdict(), Verdict::proved);
}

TEST(KernelProducts, AWrongInstanceIsRefutedWithRowTimesColumn) {
  const CheckedDerivation d =
      check_mutant("(-sin(phi))*(-sin(omega))'", "(-sin(phi))*(-cos(omega))'");
  const ClaimResult& instance = claim(step(d, "p12"), ClaimKind::instance);
  EXPECT_EQ(instance.verdict(), Verdict::refuted);
  EXPECT_THAT(dc::report::claim_message(instance), HasSubstr("row times column gives "));
  EXPECT_TRUE(instance.counterexample());
  EXPECT_EQ(dc::report::suggestion_text(instance), "sin(omega)*sin(phi)");
  EXPECT_EQ(claim(step(d, "p12"), ClaimKind::simplification).verdict(), Verdict::refuted);
}

TEST(KernelProducts, AnInstanceEqualInValueButNotAsWrittenIsUnproved) {
  const CheckedDerivation d = check_mutant("'cos(phi)*1 + 0*0 + (-sin(phi))*0'",
                                           "'cos(phi)*(sin(omega)^2 + cos(omega)^2)'");
  const ClaimResult& instance = claim(step(d, "p11"), ClaimKind::instance);
  EXPECT_EQ(instance.verdict(), Verdict::unproved);
  EXPECT_THAT(dc::report::claim_message(instance),
              HasSubstr(", equal in value but not as written"));
  EXPECT_FALSE(instance.counterexample());
  EXPECT_EQ(dc::report::suggestion_text(instance), "cos(phi)");
}

TEST(KernelProducts, AWrongEntryOfTheRotationMatrixIsRefutedAgainstTheReference) {
  const std::string text = test::read_source(products);
  const std::size_t a11 = text.find("id = \"a11\"");
  const std::size_t result = text.find("result = '", a11);
  const std::size_t end = text.find('\n', result);
  std::string mutant = text;
  mutant.replace(result, end - result, "result = 'sin(phi)*cos(kappa)'");
  const CheckedDerivation wrong =
      check(std::make_shared<derivation::Derivation>(derivation::load_text(mutant, "m.toml")));
  const ClaimResult& matrix = claim(step(wrong, "a11"), ClaimKind::matrix);
  EXPECT_EQ(matrix.what(), "result = a11 of the matrix product");
  EXPECT_EQ(matrix.verdict(), Verdict::refuted);
  EXPECT_THAT(dc::report::claim_message(matrix),
              HasSubstr("the product of elementary rotations (xyz intrinsic, "
                        "passive, in omega, phi, kappa) gives "));
  EXPECT_TRUE(matrix.counterexample());
}

}  // namespace
}  // namespace dc::kernel

// The checker of spherical derivations (src/kernel/spherical.cpp), through
// kernel::check: the construction built once and carried in the result,
// each side, angle and pole decided against it, the step's structure, the
// simplification, the target's cosine, and the links back to the model.

#include <memory>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "derivation/loader.hpp"
#include "kernel/check.hpp"
#include "support/derivation_mutants.hpp"
#include "trig/budget.hpp"
#include "trig/normal_form.hpp"

namespace dc::kernel {
namespace {

using ::testing::HasSubstr;

const std::string spherical = "derivations/tewinkel-1963-spherical.toml";

CheckedDerivation check_mutant(const std::string& from, const std::string& to,
                               const CheckOptions& options = {}) {
  std::string text = test::read_source(spherical);
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return check(std::make_shared<derivation::Derivation>(derivation::load_text(text, "mutant.toml")),
               options);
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

TEST(KernelSpherical, TheShippedDerivationIsProvedAndCarriesItsConstruction) {
  const CheckedDerivation d = check_mutant("", "");
  EXPECT_EQ(d.verdict(), Verdict::proved);
  EXPECT_EQ(d.construction_failure(), "");
  EXPECT_EQ(d.construction().names().size(), 9u);
  ASSERT_FALSE(d.setup().empty());
  EXPECT_EQ(d.setup().front().what(), "construction of 9 points");
  EXPECT_EQ(d.setup().front().verdict(), Verdict::proved);
  ASSERT_EQ(d.steps().size(), d.model().spherical_steps.size());
  for (std::size_t i = 0; i < d.steps().size(); ++i) {
    const StepResult& s = d.steps()[i];
    EXPECT_EQ(s.spherical_step(), &d.model().spherical_steps[i]) << s.id();
    // Each claim of the model has its result, pointing back at it.
    std::size_t linked = 0;
    for (const auto& c : s.claims()) linked += c.model_claim() != nullptr ? 1u : 0u;
    EXPECT_EQ(linked, s.spherical_step()->claims.size()) << s.id();
  }
  // a31 = sin(phi), by the normal form.
  const auto& a31 = d.matrix()[2][0];
  ASSERT_TRUE(a31);
  const GiNaC::ex phi = *d.model().symbols->find("phi");
  trig::Budget budget;
  EXPECT_TRUE(trig::normal_form(*a31 - GiNaC::sin(phi), budget).numerator.is_zero()) << *a31;
}

TEST(KernelSpherical, AWrongSideIsRefutedAgainstTheConstructionsCosine) {
  const CheckedDerivation d =
      check_mutant("value = 'phi'\nwhy = \"the second rotation turns z*' into z",
                   "value = 'kappa'\nwhy = \"the second rotation turns z*' into z");
  const ClaimResult& side = claim(step(d, "a31"), ClaimKind::side, "side zz*'");
  EXPECT_EQ(side.what(), "side zz*' = kappa");
  EXPECT_EQ(side.verdict(), Verdict::refuted);
  EXPECT_THAT(side.message(),
              HasSubstr("cos(kappa) = cos(kappa), but the construction gives cos zz*' = "));
  EXPECT_TRUE(side.counterexample());
  EXPECT_EQ(side.suggestion(), "phi");
}

TEST(KernelSpherical, APointOffTheEquatorRefutesThePole) {
  const CheckedDerivation d =
      check_mutant("equator = [\"x*\", \"z\", \"z*'\"]", "equator = [\"x*\", \"z\", \"y*\"]");
  const ClaimResult& pole = claim(step(d, "a31"), ClaimKind::pole);
  EXPECT_EQ(pole.what(), "y*' is a pole of the great circle through x* z y*");
  EXPECT_EQ(pole.verdict(), Verdict::refuted);
  EXPECT_THAT(pole.message(), HasSubstr("cos y*'y* = 0"));
}

TEST(KernelSpherical, AnArcThatIsNotTheTargetsIsRefutedWithTheTarget) {
  const CheckedDerivation d = check_mutant("target = \"a31\"", "target = \"a13\"");
  const ClaimResult& target = claim(step(d, "a31"), ClaimKind::structure, "is the target");
  EXPECT_EQ(target.verdict(), Verdict::refuted);
  EXPECT_EQ(target.message(), "a13 is the cosine of the arc from x to z*, not x*z");
  EXPECT_EQ(target.suggestion(), "a31");
}

TEST(KernelSpherical, AWrongResultFailsTheSimplificationAndTheGeometry) {
  const CheckedDerivation d = check_mutant("result = 'sin(phi)'", "result = 'cos(phi)'");
  const StepResult& a31 = step(d, "a31");
  EXPECT_EQ(a31.verdict(), Verdict::refuted);
  const ClaimResult& simplification = claim(a31, ClaimKind::simplification);
  EXPECT_EQ(simplification.verdict(), Verdict::refuted);
  EXPECT_EQ(simplification.suggestion(), "sin(phi)");
  const ClaimResult& geometry = claim(a31, ClaimKind::geometry);
  EXPECT_EQ(geometry.what(), "result = cos zx* in the construction");
  EXPECT_EQ(geometry.verdict(), Verdict::refuted);
  EXPECT_EQ(geometry.message().rfind("the construction gives sin(phi)", 0), 0u)
      << geometry.message();
}

TEST(KernelSpherical, AConstructionOverBudgetLeavesEveryStepUnproved) {
  CheckOptions tiny;
  tiny.work_units = 1;
  const CheckedDerivation d = check_mutant("", "", tiny);
  EXPECT_EQ(d.verdict(), Verdict::unproved);
  EXPECT_NE(d.construction_failure(), "");
  EXPECT_EQ(d.setup().front().verdict(), Verdict::unproved);
  EXPECT_THAT(d.setup().front().message(), HasSubstr("the construction could not be built: "));
  for (const auto& s : d.steps()) {
    EXPECT_EQ(s.verdict(), Verdict::unproved) << s.id();
    EXPECT_EQ(claim(s, ClaimKind::structure, "construction").message(),
              "the construction was not built");
  }
}

}  // namespace
}  // namespace dc::kernel

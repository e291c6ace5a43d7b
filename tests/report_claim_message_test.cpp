// The words of the kernel's findings (src/report/claim_message.cpp): each
// kind of finding worded from its structure, a claim's findings joined, the
// suggestion in the file's syntax and a consequence named by its cause.

#include <memory>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "derivation/loader.hpp"
#include "kernel/check.hpp"
#include "report/claim_message.hpp"
#include "support/derivation_mutants.hpp"

namespace dc::report {
namespace {

using kernel::ClaimKind;
using kernel::ClaimResult;
using kernel::Finding;
using kernel::FindingKind;
using kernel::StepResult;
using kernel::Verdict;
using ::testing::HasSubstr;

const std::string spherical = "derivations/tewinkel-1963-spherical.toml";

kernel::CheckedDerivation check_mutant(const std::string& from, const std::string& to) {
  std::string text = test::read_source(spherical);
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return kernel::check(
      std::make_shared<derivation::Derivation>(derivation::load_text(text, "mutant.toml")), {});
}

const StepResult& step(const kernel::CheckedDerivation& d, const std::string& id) {
  for (const auto& s : d.steps())
    if (s.id() == id) return s;
  ADD_FAILURE() << "no step " << id;
  return d.steps().front();
}

const ClaimResult& claim(const StepResult& s, ClaimKind kind, const std::string& what = "") {
  for (const auto& c : s.claims())
    if (c.kind() == kind && c.what().find(what) != std::string::npos) return c;
  ADD_FAILURE() << "no claim " << what;
  return s.claims().front();
}

Finding range(bool linear, bool strict, int low_degrees, int high_degrees, Verdict verdict,
              const GiNaC::ex& value) {
  Finding f;
  f.kind = FindingKind::range;
  f.verdict = verdict;
  f.claimed = value;
  f.range = kernel::RangeFacts{linear, strict, cln::cl_RA(low_degrees) / 180,
                               cln::cl_RA(high_degrees) / 180};
  return f;
}

TEST(ReportClaimMessage, ARangeIsWordedFromItsCornersInDegrees) {
  expr::SymbolTable symbols;
  const GiNaC::ex phi = symbols.declare("phi");
  EXPECT_EQ(finding_text(range(true, false, 0, 90, Verdict::proved, GiNaC::Pi / 2 - phi), symbols),
            "90deg - phi ranges over (0°, 90°) in the domain, inside [0°, 180°]");
  EXPECT_EQ(
      finding_text(range(true, true, -270, -270, Verdict::refuted, -3 * GiNaC::Pi / 2), symbols),
      "-270deg is -270°, not inside (0°, 180°)");
  EXPECT_EQ(finding_text(range(false, false, 0, 0, Verdict::unproved, GiNaC::pow(phi, 2)), symbols),
            "phi^2 is not linear in the angles, so its range is not checked");
}

TEST(ReportClaimMessage, TheDecidersAccountFollowsTheFindingsWords) {
  expr::SymbolTable symbols;
  Finding f;
  f.kind = FindingKind::pole_point;
  f.points = {"y*'", "y*"};
  EXPECT_EQ(finding_text(f, symbols), "cos y*'y* = 0");
  f.decider_reason = "the normal form of the difference is not zero";
  EXPECT_EQ(finding_text(f, symbols),
            "cos y*'y* = 0: the normal form of the difference is not zero");
  f.kind = FindingKind::identity;  // no words of its own: the decider's alone
  EXPECT_EQ(finding_text(f, symbols), "the normal form of the difference is not zero");
}

TEST(ReportClaimMessage, AWrongSideSaysWhatTheClaimAndTheConstructionGive) {
  const auto d = check_mutant("value = 'phi'\nwhy = \"the second rotation turns z*' into z",
                              "value = 'kappa'\nwhy = \"the second rotation turns z*' into z");
  const ClaimResult& side = claim(step(d, "a31"), ClaimKind::side, "side zz*'");
  EXPECT_THAT(claim_message(side),
              HasSubstr("cos(kappa) = cos(kappa), but the construction gives cos zz*' = cos(phi)"));
  // The range check's finding follows the cosine's.
  EXPECT_THAT(claim_message(side),
              HasSubstr("; kappa ranges over (0°, 90°) in the domain, inside"));
  EXPECT_EQ(suggestion_text(side), "phi");
}

TEST(ReportClaimMessage, StructureAndConstructionClaimsAreWorded) {
  const auto d = check_mutant("target = \"a31\"", "target = \"a13\"");
  const ClaimResult& target = claim(step(d, "a31"), ClaimKind::structure, "is the target");
  EXPECT_EQ(claim_message(target), "a13 is the cosine of the arc from x to z*, not x*z");
  EXPECT_EQ(suggestion_text(target), "a31");

  const auto wrong = check_mutant("result = 'sin(phi)'", "result = 'cos(phi)'");
  const StepResult& a31 = step(wrong, "a31");
  EXPECT_EQ(suggestion_text(claim(a31, ClaimKind::simplification)), "sin(phi)");
  EXPECT_EQ(
      claim_message(claim(a31, ClaimKind::geometry)).rfind("the construction gives sin(phi)", 0),
      0u);
}

TEST(ReportClaimMessage, APointOffTheEquatorIsNamed) {
  const auto d =
      check_mutant("equator = [\"x*\", \"z\", \"z*'\"]", "equator = [\"x*\", \"z\", \"y*\"]");
  EXPECT_THAT(claim_message(claim(step(d, "a31"), ClaimKind::pole)), HasSubstr("cos y*'y* = 0"));
}

TEST(ReportClaimMessage, AConsequenceIsNamedByItsCausesStatement) {
  // A wrong side makes the instance disagree: the instance follows from it.
  const auto d = check_mutant("value = 'phi'\nwhy = \"the second rotation turns z*' into z",
                              "value = 'kappa'\nwhy = \"the second rotation turns z*' into z");
  const StepResult& a31 = step(d, "a31");
  const ClaimResult& instance = claim(a31, ClaimKind::instance);
  ASSERT_TRUE(instance.consequence_of());
  EXPECT_EQ(consequence_text(instance, a31.claims()), "side zz*' = kappa");
  EXPECT_EQ(consequence_text(instance, {}), "");  // not among the claims given
  EXPECT_EQ(suggestion_text(instance), "");       // a consequence carries no fix
}

TEST(ReportClaimMessage, AnUnstatedHypothesisSuggestsTheClaimToAdd) {
  const auto d = check_mutant("right-angle = [\"x\", \"x*'\", \"x*\"]",
                              "arc = [\"x\", \"z\"]\nvalue = '90deg'");
  const ClaimResult& h = claim(step(d, "a11"), ClaimKind::hypothesis, "right angle at x*'");
  EXPECT_EQ(claim_message(h),
            "the right angle at x*' is the rule's hypothesis but is not stated: add a right-angle "
            "claim (the construction proves it)");
  EXPECT_EQ(suggestion_text(h), "right-angle = [\"x\", \"x*'\", \"x*\"]");
}

}  // namespace
}  // namespace dc::report

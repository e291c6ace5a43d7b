// The range conditions of claimed sides and angles (src/kernel/ranges.cpp):
// a value with the right cosine is still wrong outside [0°, 180°] over the
// whole domain, with a point inside the domain where it is outside.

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

const std::string spherical = "derivations/tewinkel-1963-spherical.toml";

// The shipped file with its first `from` replaced by `to`, checked.
CheckedDerivation check_mutant(const std::string& from, const std::string& to) {
  return test::check_mutant(spherical, from, to);
}

// The result of step a31's claim of the side from `a` to `b`.
const ClaimResult& a31_side(const CheckedDerivation& d, const std::string& a,
                            const std::string& b) {
  const StepResult& a31 = d.steps().front();
  EXPECT_EQ(a31.id(), "a31");
  for (const auto& c : a31.claims()) {
    const derivation::Claim* claim = c.model_claim();
    if (claim != nullptr && claim->kind == derivation::Claim::Kind::arc &&
        claim->points[0].text == a && claim->points[1].text == b)
      return c;
  }
  ADD_FAILURE() << "no result for the side " << a << b;
  return a31.claims().front();
}

const ClaimResult& side_x_star_z(const CheckedDerivation& d) { return a31_side(d, "x*", "z"); }

TEST(KernelRanges, ASideInsideTheRangeOverTheWholeDomainIsProved) {
  const CheckedDerivation d = check_mutant("", "");
  const ClaimResult& side = side_x_star_z(d);
  EXPECT_EQ(side.verdict(), Verdict::proved);
  EXPECT_THAT(dc::report::claim_message(side),
              HasSubstr("ranges over (0°, 90°) in the domain, inside [0°, 180°]"));
}

TEST(KernelRanges, ANegativeSideWithTheRightCosineIsRefutedWithAPointInTheDomain) {
  const CheckedDerivation d = check_mutant("value = '90deg - phi'", "value = 'phi - 90deg'");
  const ClaimResult& side = side_x_star_z(d);
  EXPECT_EQ(side.verdict(), Verdict::refuted);
  EXPECT_THAT(dc::report::claim_message(side),
              HasSubstr("ranges over (-90°, 0°) in the domain, not inside [0°, 180°]"));
  ASSERT_TRUE(side.counterexample());
  EXPECT_EQ(side.counterexample()->right_value, "0°");
  EXPECT_EQ(side.counterexample()->angles.size(), 3u);
}

TEST(KernelRanges, ASideBeyondAHalfTurnIsRefutedAgainst180Degrees) {
  const CheckedDerivation d = check_mutant("value = '90deg - phi'", "value = '270deg + phi'");
  const ClaimResult& side = side_x_star_z(d);
  EXPECT_EQ(side.verdict(), Verdict::refuted);
  EXPECT_THAT(dc::report::claim_message(side),
              HasSubstr("ranges over (270°, 360°) in the domain, not inside [0°, 180°]"));
  ASSERT_TRUE(side.counterexample());
  EXPECT_EQ(side.counterexample()->right_value, "180°");
}

TEST(KernelRanges, AConstantSideOutsideTheRangeIsRefutedEverywhere) {
  const CheckedDerivation d = check_mutant("value = '90deg'", "value = '-270deg'");
  const ClaimResult* side = &a31_side(d, "x*", "z*'");
  EXPECT_EQ(side->verdict(), Verdict::refuted);
  EXPECT_THAT(dc::report::claim_message(*side), HasSubstr("is -270°, not inside [0°, 180°]"));
}

}  // namespace
}  // namespace dc::kernel

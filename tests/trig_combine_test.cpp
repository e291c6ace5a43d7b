// The one rule that combines verdicts (trig::combine), used for steps,
// derivations, whole verifications and matrix claims alike.

#include <vector>

#include <gtest/gtest.h>

#include "trig/verdict.hpp"

namespace dc::trig {
namespace {

// The bug: combining no verdicts gave PROVED, so a group with nothing in it
// (no claims, no derivations) passed as proved.
TEST(TrigCombine, NoVerdictsIsUnprovedNotProved) {
  const std::vector<Verdict> none;
  EXPECT_EQ(combine(none), Verdict::unproved);
  EXPECT_EQ(combine({}), Verdict::unproved);
}

TEST(TrigCombine, RefutedWinsOverUnprovedAndProved) {
  EXPECT_EQ(combine({Verdict::proved, Verdict::unproved, Verdict::refuted}), Verdict::refuted);
  EXPECT_EQ(combine({Verdict::refuted}), Verdict::refuted);
}

TEST(TrigCombine, UnprovedWhenOneIsAndNoneIsRefuted) {
  EXPECT_EQ(combine({Verdict::proved, Verdict::unproved, Verdict::proved}), Verdict::unproved);
}

TEST(TrigCombine, ProvedOnlyWhenEveryOneIs) {
  EXPECT_EQ(combine({Verdict::proved}), Verdict::proved);
  EXPECT_EQ(combine({Verdict::proved, Verdict::proved, Verdict::proved}), Verdict::proved);
}

}  // namespace
}  // namespace dc::trig

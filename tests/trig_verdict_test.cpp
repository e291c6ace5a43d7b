// Verdicts: their names, the one combining rule checked against its
// definition for every list of up to four verdicts, and that nothing but the
// decider can make an IdentityVerdict. (tests/trig_combine_test.cpp keeps
// the regression for the empty list.)

#include <array>
#include <span>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include "trig/verdict.hpp"

namespace dc::trig {
namespace {

constexpr std::array<Verdict, 3> all_verdicts{Verdict::proved, Verdict::refuted, Verdict::unproved};

// The rule as the header states it.
Verdict by_definition(const std::vector<Verdict>& verdicts) {
  bool any_refuted = false, any_unproved = false;
  for (const Verdict v : verdicts) {
    any_refuted |= v == Verdict::refuted;
    any_unproved |= v == Verdict::unproved;
  }
  if (any_refuted) return Verdict::refuted;
  if (any_unproved || verdicts.empty()) return Verdict::unproved;
  return Verdict::proved;
}

TEST(TrigVerdict, Names) {
  EXPECT_STREQ(to_string(Verdict::proved), "PROVED");
  EXPECT_STREQ(to_string(Verdict::refuted), "REFUTED");
  EXPECT_STREQ(to_string(Verdict::unproved), "UNPROVED");
}

TEST(TrigVerdict, CombineFollowsItsDefinitionForEveryShortList) {
  std::vector<std::vector<Verdict>> lists{{}};
  for (std::size_t length = 1; length <= 4; ++length) {
    std::vector<std::vector<Verdict>> longer;
    for (const auto& list : lists) {
      if (list.size() != length - 1) continue;
      for (const Verdict v : all_verdicts) {
        auto extended = list;
        extended.push_back(v);
        longer.push_back(extended);
      }
    }
    lists.insert(lists.end(), longer.begin(), longer.end());
  }
  ASSERT_EQ(lists.size(), 1u + 3u + 9u + 27u + 81u);
  for (const auto& list : lists) {
    EXPECT_EQ(combine(std::span<const Verdict>(list)), by_definition(list)) << list.size();
  }
  // Order does not matter, and combining is idempotent.
  EXPECT_EQ(combine({Verdict::unproved, Verdict::refuted}),
            combine({Verdict::refuted, Verdict::unproved}));
  EXPECT_EQ(combine({combine({Verdict::proved}), Verdict::proved}), Verdict::proved);
}

TEST(TrigVerdict, OnlyTheDeciderMakesIdentityVerdicts) {
  static_assert(!std::is_default_constructible_v<IdentityVerdict>);
  static_assert(!std::is_constructible_v<IdentityVerdict, Verdict>);
  // Copies of a decided verdict stay possible (results carry them).
  static_assert(std::is_copy_constructible_v<IdentityVerdict>);
  SUCCEED() << "checked at compile time";
}

TEST(TrigVerdict, ACounterexampleIsExactUnlessSaidOtherwise) {
  const Counterexample c;
  EXPECT_TRUE(c.exact);
  EXPECT_TRUE(c.angles.empty());
  const AngleValue a;
  EXPECT_TRUE(a.exact_degrees);
  EXPECT_TRUE(a.exact_value.empty());
}

}  // namespace
}  // namespace dc::trig

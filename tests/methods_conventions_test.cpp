// Tests of methods/conventions: the twelve three-axis sequences in their
// documented order, their kinds, and the entry of each one's matrix that
// holds the middle angle alone (what the inverse formulas read).

#include <algorithm>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "methods/conventions.hpp"
#include "methods/rotation.hpp"
#include "trig/budget.hpp"
#include "trig/decide.hpp"
#include "trig/verdict.hpp"

namespace dc::methods {
namespace {

std::size_t index_of(Axis axis) { return static_cast<std::size_t>(axis); }

TEST(ThreeAxisSequences, TheTwelveInTheDocumentedOrder) {
  const std::vector<std::string_view> documented{"xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
                                                 "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};
  const auto& sequences = three_axis_sequences();
  EXPECT_TRUE(std::equal(sequences.begin(), sequences.end(), documented.begin(), documented.end()));
  // One table, not a fresh copy per call.
  EXPECT_EQ(&three_axis_sequences(), &sequences);
}

TEST(ThreeAxisSequences, AreExactlyTheWordsWithConsecutiveAxesDistinct) {
  std::set<std::string> expected;
  for (const char a : {'x', 'y', 'z'}) {
    for (const char b : {'x', 'y', 'z'}) {
      for (const char c : {'x', 'y', 'z'}) {
        if (a != b && b != c) expected.insert(std::string{a, b, c});
      }
    }
  }
  std::set<std::string> listed;
  for (const auto s : three_axis_sequences()) listed.insert(std::string(s));
  EXPECT_EQ(listed.size(), 12u);  // no duplicates
  EXPECT_EQ(listed, expected);
}

TEST(SequenceKind, FirstSixTaitBryanLastSixProperEuler) {
  const auto& sequences = three_axis_sequences();
  for (std::size_t k = 0; k < sequences.size(); ++k) {
    const SequenceKind kind = sequence_kind(parse_sequence(sequences[k]));
    EXPECT_EQ(kind, k < 6 ? SequenceKind::tait_bryan : SequenceKind::proper_euler) << sequences[k];
  }
}

TEST(SequenceKind, EverythingElseIsOther) {
  EXPECT_EQ(sequence_kind({}), SequenceKind::other);
  for (const char* text : {"x", "xy", "xxy", "xyy", "xxx", "zzx", "xyzx", "xyxy", "zxzxz"}) {
    EXPECT_EQ(sequence_kind(parse_sequence(text)), SequenceKind::other) << text;
  }
}

trig::Verdict decide(const GiNaC::ex& lhs, const GiNaC::ex& rhs) {
  return trig::IdentityDecider{}.decide(lhs, rhs).verdict();
}

// A proper Euler sequence L1 L2 L1 has cos(a2) alone on the diagonal at L1:
// the outer rotations both fix axis L1. A Tait-Bryan L1 L2 L3 has +-sin(a2)
// alone where row L3 meets column L1 (intrinsic) or row L1 column L3
// (extrinsic). Proved by the normal form for all 24 conventions.
TEST(SequenceKind, EachKindHasTheMiddleAngleAloneInOneEntry) {
  const GiNaC::symbol a1("a1"), a2("a2"), a3("a3");
  for (const auto text : three_axis_sequences()) {
    const std::vector<Axis> axes = parse_sequence(text);
    for (const Convention convention : {Convention::intrinsic, Convention::extrinsic}) {
      trig::Budget budget;
      const Matrix3 r = rotation_matrix(axes, {a1, a2, a3}, convention, budget);
      const std::string what = std::string(text) + " " + convention_name(convention);
      const std::size_t first = index_of(axes[0]);
      const std::size_t last = index_of(axes[2]);
      if (sequence_kind(axes) == SequenceKind::proper_euler) {
        EXPECT_EQ(decide(r[first][first], GiNaC::cos(a2)), trig::Verdict::proved) << what;
        continue;
      }
      const GiNaC::ex& entry =
          convention == Convention::intrinsic ? r[last][first] : r[first][last];
      const trig::Verdict plus = decide(entry, GiNaC::sin(a2));
      const trig::Verdict minus = decide(entry, -GiNaC::sin(a2));
      EXPECT_TRUE((plus == trig::Verdict::proved && minus == trig::Verdict::refuted) ||
                  (plus == trig::Verdict::refuted && minus == trig::Verdict::proved))
          << what << ": " << entry;
    }
  }
}

// The paper's xyz (omega, phi, kappa) has a31 = sin(phi): the sign fixed.
TEST(SequenceKind, ThePapersSequenceHasSinPhiAtRowThreeColumnOne) {
  const GiNaC::symbol omega("omega"), phi("phi"), kappa("kappa");
  trig::Budget budget;
  const Matrix3 r =
      rotation_matrix(parse_sequence("xyz"), {omega, phi, kappa}, Convention::intrinsic, budget);
  EXPECT_EQ(decide(r[2][0], GiNaC::sin(phi)), trig::Verdict::proved);
}

}  // namespace
}  // namespace dc::methods

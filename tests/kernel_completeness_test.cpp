// The entry ledger (src/kernel/completeness.cpp): every entry a11..a33 is
// derived exactly once, or exactly the subset `derives` declares; a second
// derivation, an undeclared entry or a missing one is a REFUTED structure claim.

#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "kernel/completeness.hpp"
#include "report/claim_message.hpp"

namespace dc::kernel::detail {
namespace {

derivation::Name name(const std::string& text, std::size_t line) { return {text, {line, 3}}; }

derivation::Derivation model_deriving(std::optional<std::vector<std::string>> derives) {
  derivation::Derivation d;
  d.method_position = {4, 1};
  d.derives_position = {5, 1};
  if (derives) {
    d.derives.emplace();
    for (const auto& e : *derives) d.derives->push_back(name(e, 5));
  }
  return d;
}

const std::vector<std::string> all_entries{"a11", "a12", "a13", "a21", "a22",
                                           "a23", "a31", "a32", "a33"};

TEST(KernelCompleteness, AllNineEntriesOnceIsProvedAtTheMethod) {
  const derivation::Derivation d = model_deriving(std::nullopt);
  EntryLedger ledger(d);
  for (std::size_t i = 0; i < all_entries.size(); ++i) {
    EXPECT_FALSE(
        ledger.record(name("s" + std::to_string(i), 10 + i), name(all_entries[i], 10 + i)));
    EXPECT_TRUE(ledger.last_was_first());
  }
  const ClaimResult c = ledger.coverage();
  EXPECT_EQ(c.verdict(), Verdict::proved);
  EXPECT_EQ(c.kind(), ClaimKind::structure);
  EXPECT_EQ(c.position(), d.method_position);
  EXPECT_EQ(c.what(), "the file derives each of the 9 entries of the matrix");
  EXPECT_EQ(dc::report::claim_message(c), "each entry a11 to a33 is derived exactly once");
}

TEST(KernelCompleteness, MissingEntriesAreNamedInOrderAndRefuted) {
  const derivation::Derivation d = model_deriving(std::nullopt);
  EntryLedger ledger(d);
  for (const auto& e : all_entries)
    if (e != "a12" && e != "a23" && e != "a33") (void)ledger.record(name("s", 1), name(e, 1));
  const ClaimResult c = ledger.coverage();
  EXPECT_EQ(c.verdict(), Verdict::refuted);
  EXPECT_EQ(dc::report::claim_message(c),
            "a12, a23 and a33 are not derived (the file derives 6 of the 9 entries; declare "
            "`derives = [...]` to derive a subset)");
}

TEST(KernelCompleteness, OneMissingEntryIsSingular) {
  const derivation::Derivation d = model_deriving(std::nullopt);
  EntryLedger ledger(d);
  for (const auto& e : all_entries)
    if (e != "a31") (void)ledger.record(name("s", 1), name(e, 1));
  EXPECT_EQ(dc::report::claim_message(ledger.coverage()),
            "a31 is not derived (the file derives 8 of the 9 entries; declare `derives = [...]` "
            "to derive a subset)");
}

TEST(KernelCompleteness, ASecondDerivationIsRefutedAtItsTargetNamingTheFirst) {
  const derivation::Derivation d = model_deriving(std::nullopt);
  EntryLedger ledger(d);
  EXPECT_FALSE(ledger.record(name("first", 7), name("a22", 8)));
  const std::optional<ClaimResult> again = ledger.record(name("second", 20), name("a22", 21));
  ASSERT_TRUE(again);
  EXPECT_FALSE(ledger.last_was_first());
  EXPECT_EQ(again->verdict(), Verdict::refuted);
  EXPECT_EQ(again->kind(), ClaimKind::structure);
  EXPECT_EQ(again->position(), (derivation::SourcePosition{21, 3}));
  EXPECT_EQ(again->what(), "a22 is derived once");
  EXPECT_EQ(dc::report::claim_message(*again),
            "a22 is derived twice: first by step 'first' (line 7), again by step 'second'; each "
            "entry is derived exactly once");
  // A duplicate does not count twice, nor hide a missing entry.
  EXPECT_EQ(ledger.coverage().verdict(), Verdict::refuted);
}

TEST(KernelCompleteness, ADeclaredSubsetIsProvedAtDerivesWhenEachIsDerived) {
  const derivation::Derivation d = model_deriving(std::vector<std::string>{"a13", "a31"});
  EntryLedger ledger(d);
  EXPECT_FALSE(ledger.record(name("s1", 9), name("a31", 9)));
  EXPECT_FALSE(ledger.record(name("s2", 12), name("a13", 12)));
  const ClaimResult c = ledger.coverage();
  EXPECT_EQ(c.verdict(), Verdict::proved);
  EXPECT_EQ(c.position(), d.derives_position);
  EXPECT_EQ(c.what(), "the file derives each entry it declares in `derives`");
  EXPECT_EQ(dc::report::claim_message(c), "each of the 2 declared entries is derived exactly once");
}

TEST(KernelCompleteness, AnEntryOutsideTheSubsetIsRefutedAndAMissingOneCounted) {
  const derivation::Derivation d = model_deriving(std::vector<std::string>{"a13", "a31"});
  EntryLedger ledger(d);
  const std::optional<ClaimResult> extra = ledger.record(name("s1", 9), name("a11", 10));
  ASSERT_TRUE(extra);
  EXPECT_TRUE(ledger.last_was_first());
  EXPECT_EQ(extra->verdict(), Verdict::refuted);
  EXPECT_EQ(extra->what(), "a11 is one of the entries the file derives");
  EXPECT_EQ(dc::report::claim_message(*extra),
            "a11 is not in the file's `derives` (line 5); add it there or remove the step");
  EXPECT_EQ(extra->position(), (derivation::SourcePosition{10, 3}));
  const ClaimResult c = ledger.coverage();
  EXPECT_EQ(c.verdict(), Verdict::refuted);
  EXPECT_EQ(dc::report::claim_message(c),
            "a13 and a31 are not derived (the file derives 0 of the 2 declared entries)");
}

}  // namespace
}  // namespace dc::kernel::detail

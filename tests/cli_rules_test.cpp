// `derivcheck rules`, run as a process: the text and JSON listings, the
// JSON shape, and the exit code (1 while a rule is UNPROVED).

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

namespace dc::cli {
namespace {

using dc::test::run_derivcheck;
using testing::HasSubstr;

TEST(RulesCommand, JsonListsEveryRuleWithItsVerdict) {
  const auto r = run_derivcheck({"rules", "--format", "json"});
  // Half-angle formulas and others are outside the fragment: not all PROVED.
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.at("rules").is_array());
  ASSERT_GE(j["rules"].size(), 20u);
  bool law_of_cosines = false;
  for (const auto& rule : j["rules"]) {
    for (const char* key : {"id", "name", "statement", "hypotheses", "verdict"}) {
      EXPECT_TRUE(rule.at(key).is_string()) << key;
    }
    const std::string verdict = rule["verdict"];
    EXPECT_TRUE(verdict == "PROVED" || verdict == "UNPROVED") << rule.dump();
    if (rule["id"] == "law-of-cosines") {
      law_of_cosines = true;
      EXPECT_EQ(verdict, "PROVED");
      EXPECT_EQ(rule["statement"], "cos(a) = cos(b)*cos(c) + sin(b)*sin(c)*cos(A)");
    }
  }
  EXPECT_TRUE(law_of_cosines);
  EXPECT_EQ(j["rules"][0]["id"], "napier-sin-a-sin-c");
}

TEST(RulesCommand, TextNamesEachRuleAndWhyOneIsUnproved) {
  const auto r = run_derivcheck({"rules"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.out, HasSubstr("napier-cos-c: PROVED  Napier's rule (right-triangle): cos c = "
                               "cos a cos b\n  cos(c) = cos(a)*cos(b)  where C = 90deg"));
  EXPECT_THAT(r.out, HasSubstr("girard: UNPROVED"));
  EXPECT_THAT(r.out, HasSubstr("  why: an area"));
}

TEST(RulesCommand, UnknownFormatIsAUsageError) {
  EXPECT_EQ(run_derivcheck({"rules", "--format", "xml"}).exit_code, 2);
}

}  // namespace
}  // namespace dc::cli

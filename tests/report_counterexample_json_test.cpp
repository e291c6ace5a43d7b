// Tests of report/counterexample_json: the one shape every command writes.

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "report/counterexample_json.hpp"
#include "trig/verdict.hpp"

namespace dc::report {
namespace {

trig::Counterexample point() {
  trig::Counterexample c;
  c.angles = {{"x", "30", true, ""}, {"y", "53.130102354156", false, "2*atan(1/2)"}};
  c.left_value = "0.5";
  c.right_value = "0.6";
  c.exact = false;
  return c;
}

TEST(CounterexampleJson, KeysInOrderWithDegreesAsText) {
  const nlohmann::ordered_json j = counterexample_json(point());
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"degrees", "left", "right", "exact", "exact_values"}));
  EXPECT_EQ(j["degrees"], nlohmann::ordered_json({{"x", "30"}, {"y", "53.130102354156"}}));
  EXPECT_EQ(j["left"], "0.5");
  EXPECT_EQ(j["right"], "0.6");
  EXPECT_EQ(j["exact"], false);
}

TEST(CounterexampleJson, ExactValuesOnlyForAnglesNotExactInDegrees) {
  const nlohmann::ordered_json j = counterexample_json(point());
  EXPECT_EQ(j["exact_values"], nlohmann::ordered_json({{"y", "2*atan(1/2)"}}));
  trig::Counterexample exact;
  exact.angles = {{"x", "45", true, ""}};
  EXPECT_TRUE(counterexample_json(exact)["exact_values"].is_object());
  EXPECT_TRUE(counterexample_json(exact)["exact_values"].empty());
  EXPECT_EQ(counterexample_json(exact)["exact"], true);
}

}  // namespace
}  // namespace dc::report

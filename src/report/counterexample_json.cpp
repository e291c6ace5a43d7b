#include "report/counterexample_json.hpp"

namespace dc::report {

nlohmann::ordered_json counterexample_json(const trig::Counterexample& c) {
  nlohmann::ordered_json degrees = nlohmann::ordered_json::object();
  nlohmann::ordered_json exact_values = nlohmann::ordered_json::object();
  for (const auto& a : c.angles) {
    degrees[a.name] = a.degrees;
    if (!a.exact_degrees && !a.exact_value.empty()) exact_values[a.name] = a.exact_value;
  }
  return {{"degrees", std::move(degrees)},
          {"left", c.left_value},
          {"right", c.right_value},
          {"exact", c.exact},
          {"exact_values", std::move(exact_values)}};
}

}  // namespace dc::report

#pragma once
// The one JSON shape of a counterexample, for every command (verify, prove,
// matrix, identify):
//
//   "counterexample": {
//     "degrees":      {"x": "30", "y": "53.130102354156"},  // every angle, as text
//     "left":         "0.5000...",   // the left side there, 50 significant digits
//     "right":        "0.8660...",   // the right side there (identify: the
//                                    // table's entry is left, the expected right)
//     "exact":        true,          // the difference was shown nonzero exactly
//                                    // (false: only to 60 digits)
//     "exact_values": {"y": "2*atan(1/2)"}  // the angles not exact in degrees
//   }
//
// Degrees are strings so that no reader rounds them through a double.

#include <nlohmann/json.hpp>

#include "trig/verdict.hpp"

namespace dc::report {

/// The counterexample object above (the value of a "counterexample" key).
[[nodiscard]] nlohmann::ordered_json counterexample_json(const trig::Counterexample& c);

}  // namespace dc::report

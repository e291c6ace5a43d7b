#pragma once
// The JSON format of `derivcheck verify` (a contract, docs/architecture.md, "The command-line
// contract"):
//   {"derivations": [{"file", "title", "method", "verdict", "setup": [CLAIM],
//     "steps": [{"id", "equation", "target", "verdict", "result",
//                "position": {"line", "column"}, "claims": [CLAIM]}]}],
//    "comparisons": [{"entry", "verdict", "message", "values": {METHOD: VALUE}}],
//    "errors": [LOAD ERROR LINE], "verdict": OVERALL}
// CLAIM = {"what", "verdict", "message", "kind", "position",
//          "counterexample": {ANGLE: DEGREES}, "counterexample_exact": {ANGLE: TEXT},
//          "values": {"left", "right"}, "suggestion"}; the last four only when present.

#include <iosfwd>

#include "report/verification_report.hpp"

namespace dc::report {

/// Writes `report` as one JSON document (2-space indent, keys in the order
/// above, a final newline).
void write_json(std::ostream& out, const VerificationReport& report);

}  // namespace dc::report

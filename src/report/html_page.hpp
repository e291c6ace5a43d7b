#pragma once
// report/index.html: the derivation as one self-contained interactive page
// (inline SVG, CSS and script; no network), written by `derivcheck report`
// beside README.md. Without scripts it shows the static figures, the claims
// and the equations; with them the reader turns each sphere, moves the
// angles and chooses claims (src/report/html/page.js).

#include <optional>
#include <string>

#include "report/verification_report.hpp"

namespace dc::report {

/// The page of the report's first spherical derivation, or nullopt when it
/// has none (or the kernel could not build its points). Deterministic.
[[nodiscard]] std::optional<std::string> html_page(const VerificationReport& report);

}  // namespace dc::report

#pragma once
// SVG drawings of figures on the unit sphere: the paper's lost Figs. 1-11,
// redrawn from the construction (docs/architecture.md, "Reports").

#include <map>
#include <string>

#include "figures/figure.hpp"
#include "figures/vec3.hpp"
#include "sphere/construction.hpp"

namespace dc::figures {

/// Renders `figure` with the points of `construction` evaluated at
/// `angle_degrees` (symbol name -> degrees, e.g. omega = 20, phi = 25,
/// kappa = 30). The same arguments give the same bytes in any process.
/// Throws std::invalid_argument for a point the construction lacks, a
/// triangle of neither 0 nor 3 points, an arc between antipodal points, or an
/// angle without a value.
[[nodiscard]] std::string render_svg(const sphere::Construction& construction,
                                     const std::map<std::string, double>& angle_degrees,
                                     const Figure& figure, const View& view);

/// The same, from points already evaluated (see evaluate_points), so that a
/// report drawing many figures evaluates the construction once.
[[nodiscard]] std::string render_svg(const std::map<std::string, Vec3>& points,
                                     const Figure& figure, const View& view);

}  // namespace dc::figures

#pragma once
// The figures of a spherical derivation, built from its data: Fig. 1 the
// construction, Fig. 2 the direction angles, and one per step (its triangle,
// claimed sides, poles, right angles and angles).

#include <map>
#include <string>
#include <vector>

#include "derivation/model.hpp"
#include "figures/figure.hpp"
#include "figures/vec3.hpp"
#include "kernel/results.hpp"

namespace dc::report {

struct FigureSpec {
  int number = 0;
  figures::Figure figure;
  figures::View view;
};

[[nodiscard]] std::vector<FigureSpec> derivation_figures(const derivation::Derivation& d);

/// The angles figures are drawn at (symbol name -> degrees).
[[nodiscard]] std::map<std::string, double> drawing_angles(const derivation::Derivation& d);

/// The points the kernel built, evaluated at drawing_angles for drawing.
/// Throws sphere::BadConstruction with the kernel's reason when it could
/// not build them all.
[[nodiscard]] std::map<std::string, figures::Vec3> drawing_points(
    const kernel::CheckedDerivation& d);

/// The SVG of one figure, its view turned towards its triangle.
[[nodiscard]] std::string render_figure(const std::map<std::string, figures::Vec3>& points,
                                        const FigureSpec& spec);

}  // namespace dc::report

#pragma once
// The rule catalogue: each rule is a formula for the cosine of a side of a
// spherical triangle (the step's target arc), in terms of other sides and
// angles. The kernel checks that a step's written instance is the formula
// applied to the step's claims, and each hypothesis against the geometry.

#include <optional>
#include <string_view>

#include <ginac/ginac.h>

namespace dc::sphere {

enum class Rule {
  right_triangle,  ///< cos c = cos a cos b, the right angle opposite c
  law_of_cosines,  ///< cos a = cos b cos c + sin b sin c cos A
  arc_sum,         ///< AB = AC + CB, C between A and B on one great circle
  arc_difference,  ///< AB = AC - BC, B between A and C on one great circle
};

/// The name used in derivation files ("right-triangle", ...), or nullopt.
[[nodiscard]] std::optional<Rule> rule_from_name(std::string_view name);
[[nodiscard]] const char* rule_name(Rule rule);

/// cos of the hypotenuse from the legs.
[[nodiscard]] GiNaC::ex right_triangle(const GiNaC::ex& leg1, const GiNaC::ex& leg2);
/// cos of the side opposite `angle`, from the two sides enclosing it.
[[nodiscard]] GiNaC::ex law_of_cosines(const GiNaC::ex& side1, const GiNaC::ex& side2,
                                       const GiNaC::ex& angle);
/// cos of the angle opposite `opposite`, from the two sides enclosing it.
[[nodiscard]] GiNaC::ex law_of_cosines_angle(const GiNaC::ex& side1, const GiNaC::ex& side2,
                                             const GiNaC::ex& opposite);
/// cos(AC + CB).
[[nodiscard]] GiNaC::ex arc_sum(const GiNaC::ex& ac, const GiNaC::ex& cb);
/// cos(AC - BC).
[[nodiscard]] GiNaC::ex arc_difference(const GiNaC::ex& ac, const GiNaC::ex& bc);
}  // namespace dc::sphere

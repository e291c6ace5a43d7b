// Checking a spherical derivation (DESIGN.md §5): every claimed side and
// angle against the construction, the rule's hypotheses, the instance, the
// simplification, the target's cosine and the matrix-product element.

#include "kernel/spherical.hpp"

#include <algorithm>
#include <optional>
#include <set>
#include <stdexcept>

#include "expr/bounded_expand.hpp"
#include "kernel/corrections.hpp"
#include "kernel/reference.hpp"
#include "kernel/result_maker.hpp"
#include "sphere/rules.hpp"
#include "trig/budget.hpp"
#include "trig/internal_error.hpp"
#include "trig/normal_form.hpp"
#include "trig/outside_fragment.hpp"

namespace dc::kernel::detail {
namespace {

using derivation::Claim;
using derivation::SphericalStep;
using GiNaC::ex;
using trig::Verdict;

const ex right_angle = GiNaC::Pi / 2;

bool same_pair(const std::string& a, const std::string& b, const std::string& p,
               const std::string& q) {
  return (a == p && b == q) || (a == q && b == p);
}

std::string arc_label(const std::string& a, const std::string& b) { return a + b; }

}  // namespace

// e in the kernel's normal form, for messages; e itself if that fails.
std::string SphericalChecker::simplified(const ex& e) const {
  try {
    trig::Budget budget = context_.budget();
    return context_.show(trig::simplify(e, budget));
  } catch (const trig::OutsideFragment&) {
    return context_.show(e);
  } catch (const trig::BudgetExceeded&) {
    return context_.show(e);
  }
}

SphericalChecker::SphericalChecker(const Context& context)
    : context_(context), model_(context.model()) {}

std::vector<ClaimResult> SphericalChecker::build() {
  std::vector<ClaimResult> setup;
  trig::Budget budget = context_.budget();
  std::string failure;
  derivation::SourcePosition where{1, 1};
  try {
    for (const auto& p : model_.points) {
      where = p.name.position;
      if (p.kind == derivation::Point::Kind::axis) {
        construction_.add_axis(p.name.text, p.axis);
      } else {
        construction_.add_rotated(p.name.text, p.rotate.text, p.about.text, p.angle->value, budget);
      }
    }
  } catch (const sphere::BadConstruction& e) {
    failure = e.what();
  } catch (const trig::OutsideFragment& e) {
    failure = e.what();
  } catch (const trig::BudgetExceeded& e) {
    failure = e.what();
  }
  const std::string what = "construction of " + std::to_string(model_.points.size()) + " points";
  if (failure.empty()) {
    setup.push_back(ResultMaker::claim(
        what, ClaimKind::setup, model_.points.empty() ? where : model_.points.front().name.position,
        Verdict::proved,
        "every point built exactly as a unit vector by rotations (Rodrigues' formula)"));
    built_ = true;
  } else {
    setup.push_back(ResultMaker::claim(what, ClaimKind::setup, where, Verdict::unproved,
                                       "the construction could not be built: " + failure));
  }
  if (!context_.box_valid()) {
    setup.push_back(ResultMaker::claim("domain of the angles", ClaimKind::setup, {1, 1},
                                       Verdict::unproved, context_.box_error()));
  }
  reference_ = reference_matrix(context_, setup);
  return setup;
}

// Dot and triple products of built points are small (the points are built
// within budget) and not under a catch, so they are not drawn from the pool.
ex SphericalChecker::dot(const std::string& a, const std::string& b) const {
  trig::Budget budget(context_.options().work_units);
  return sphere::dot(construction_.point(a), construction_.point(b), budget);
}

const Claim* SphericalChecker::find_arc(const SphericalStep& s, const std::string& a,
                                        const std::string& b) const {
  for (const auto& c : s.claims) {
    if (c.kind == Claim::Kind::arc && same_pair(c.points[0].text, c.points[1].text, a, b))
      return &c;
  }
  return nullptr;
}

// The claimed angle at `vertex` between the arcs to a and b, if any; else
// any claimed angle at `vertex` (so a wrong one can be named), else none.
const Claim* SphericalChecker::find_angle(const SphericalStep& s, const std::string& vertex,
                                          const std::string& a, const std::string& b) const {
  const Claim* at_vertex = nullptr;
  for (const auto& c : s.claims) {
    if ((c.kind != Claim::Kind::angle && c.kind != Claim::Kind::right_angle) ||
        c.points[1].text != vertex)
      continue;
    if (same_pair(c.points[0].text, c.points[2].text, a, b)) return &c;
    if (at_vertex == nullptr) at_vertex = &c;
  }
  return at_vertex;
}

// The claimed value of side AB, or 90 degrees when the construction puts A
// at a pole of B (A.B = 0 exactly); nullopt when neither.
std::optional<ex> SphericalChecker::side_value(const SphericalStep& s, const std::string& a,
                                               const std::string& b) const {
  if (dot(a, b).is_zero()) return right_angle;
  // The side's true value, so that an angle is judged on its own and not
  // on a wrong side next to it: the step's claim if it holds, else the value
  // the kernel proves in its place (one slip away), else a claim of the same
  // side in another step that the construction proves, else unknown.
  if (const Claim* c = find_arc(s, a, b)) {
    if (arc_holds(a, b, c->value->value)) return c->value->value;
    for (const ex& candidate : value_slips(c->value->value, angle_symbols()))
      if (arc_holds(a, b, candidate)) return candidate;
  }
  for (const auto& other : model_.spherical_steps) {
    if (&other == &s) continue;
    if (const Claim* c = find_arc(other, a, b); c && arc_holds(a, b, c->value->value))
      return c->value->value;
  }
  return side_from_construction(a, b);
}

std::optional<ex> SphericalChecker::side_from_construction(const std::string& a,
                                                           const std::string& b) const {
  // 3 * 3^n candidates: searched for at most three angle symbols.
  constexpr std::size_t max_symbols = 3;
  const std::vector<GiNaC::symbol> symbols = angle_symbols();
  if (symbols.size() > max_symbols) return std::nullopt;
  std::vector<ex> sums{0};
  for (const GiNaC::symbol& symbol : symbols) {
    std::vector<ex> next;
    for (const ex& sum : sums)
      for (const int sign : {0, 1, -1}) next.push_back(sum + sign * symbol);
    sums = std::move(next);
  }
  for (const int quarter_turns : {1, 0, 2}) {
    for (const ex& sum : sums) {
      const ex candidate = quarter_turns * right_angle + sum;
      if (arc_holds(a, b, candidate)) return candidate;
    }
  }
  return std::nullopt;
}

ClaimResult SphericalChecker::check_arc(const SphericalStep& s, const Claim& c) const {
  const std::string& a = c.points[0].text;
  const std::string& b = c.points[1].text;
  const ex& value = c.value->value;
  const std::string shown = context_.show_angle(value);
  const ex cosine = dot(a, b);
  const trig::IdentityVerdict v = context_.decide(GiNaC::cos(value), cosine);
  // Said as a teacher would: what the claim gives, and what the geometry does.
  std::string how = "cos(" + shown + ") against the construction's cos " + arc_label(a, b) + " = " +
                    context_.show(cosine);
  if (v.verdict() == Verdict::refuted) {
    how = "cos(" + shown + ") = " + simplified(GiNaC::cos(value)) +
          ", but the construction gives cos " + arc_label(a, b) + " = " + context_.show(cosine);
  }
  ClaimResult claim = ResultMaker::claim("side " + arc_label(a, b) + " = " + shown, ClaimKind::side,
                                         c.position, v, how);
  const RangeCheck range = check_range(value, shown, context_.box(), false);
  ResultMaker::combine(claim, ResultMaker::claim("", ClaimKind::side, c.position, range.verdict,
                                                 range.message, range.witness));
  if (claim.verdict() == Verdict::refuted) {
    if (auto fix = suggest_arc(s, c)) ResultMaker::set_suggestion(claim, *fix);
  }
  return claim;
}

ClaimResult SphericalChecker::check_angle(const SphericalStep& s, const Claim& c) const {
  const std::string& a = c.points[0].text;
  const std::string& vertex = c.points[1].text;
  const std::string& b = c.points[2].text;
  const bool right = c.kind == Claim::Kind::right_angle;
  const ex value = right ? right_angle : c.value->value;
  const std::string shown = context_.show_angle(value);
  const std::string label = a + vertex + b;
  const std::string what =
      right ? "right angle " + label + " at " + vertex : "angle " + label + " = " + shown;
  const ClaimKind kind = right ? ClaimKind::right_angle : ClaimKind::angle;

  if (right) {
    const trig::IdentityVerdict v = context_.decide(dot(a, b), dot(a, vertex) * dot(b, vertex));
    ClaimResult claim =
        ResultMaker::claim(what, kind, c.position, v,
                           label + " is right when " + arc_label(a, b) + " has cosine cos " +
                               arc_label(vertex, a) + " cos " + arc_label(vertex, b));
    if (claim.verdict() == Verdict::refuted) {
      if (auto fix = suggest_right_angle(s, c)) ResultMaker::set_suggestion(claim, *fix);
    }
    return claim;
  }
  ClaimResult claim = angle_from_points(a, vertex, b, value, what, kind, c.position, s);
  ResultMaker::combine(claim, [&] {
    const RangeCheck r = check_range(value, shown, context_.box(), false);
    return ResultMaker::claim("", kind, c.position, r.verdict, r.message, r.witness);
  }());
  if (claim.verdict() == Verdict::refuted) {
    if (auto fix = suggest_angle(s, c)) ResultMaker::set_suggestion(claim, *fix);
  }
  return claim;
}

// The angle at `vertex` between the great circles to a and b is `value`,
// decided from the points (docs/derivation-format.md, "Angles"). With unit
// vectors A, B, C and N = A.B - (A.C)(B.C) = (C x A).(C x B):
//   cos C sin CA sin CB = N.
// A right angle (cos value = 0) is N = 0. Otherwise, when both sides CA, CB
// are known (claimed in the file and proved, 90 degrees by a pole, or found
// in the construction as k*90deg +- angle symbols and proved) and lie
// strictly inside (0, 180) degrees, so that their sines are positive, the
// identity cos(value) sin CA sin CB = N decides the angle exactly. Without
// them, the squares (sin^2 CA = 1 - (A.C)^2 is a polynomial in the points)
//   cos^2(value) (1 - (A.C)^2)(1 - (B.C)^2) = N^2
// can only refute: where it fails the angle is neither value nor its
// supplement (it cannot fail at a degenerate point, where both sides are 0),
// and a polynomial identity that fails somewhere fails inside the domain.
// Where it holds the angle is value or 180 - value: UNPROVED.
ClaimResult SphericalChecker::angle_from_points(const std::string& a, const std::string& vertex,
                                                const std::string& b, const ex& value,
                                                const std::string& what, ClaimKind kind,
                                                derivation::SourcePosition position,
                                                const SphericalStep& s) const {
  const ex numerator = dot(a, b) - dot(a, vertex) * dot(b, vertex);
  const std::string cosines = "the construction's cos " + arc_label(a, b) + " - cos " +
                              arc_label(vertex, a) + " cos " + arc_label(vertex, b);
  const std::string shown = context_.show_angle(value);
  if (context_.decide(GiNaC::cos(value), 0).proved()) {
    return ResultMaker::claim(what, kind, position, context_.decide(numerator, 0),
                              "a right angle at " + vertex + ": " + cosines + " must be 0");
  }
  const auto side_a = side_value(s, vertex, a);
  const auto side_b = side_value(s, vertex, b);
  if (side_a && side_b) {
    ClaimResult claim = ResultMaker::claim(
        what, kind, position,
        context_.decide(GiNaC::cos(value) * GiNaC::sin(*side_a) * GiNaC::sin(*side_b), numerator),
        "cos(" + shown + ") sin " + arc_label(vertex, a) + " sin " + arc_label(vertex, b) +
            " against " + cosines);
    // sin of the enclosing sides must be positive for the formula to give C.
    for (const ex& side : {*side_a, *side_b}) {
      const RangeCheck r = check_range(side, context_.show_angle(side), context_.box(), true);
      ResultMaker::combine(claim,
                           ResultMaker::claim("", kind, position, r.verdict, r.message, r.witness));
    }
    return claim;
  }
  const ex sin2_a = 1 - GiNaC::pow(dot(vertex, a), 2);
  const ex sin2_b = 1 - GiNaC::pow(dot(vertex, b), 2);
  const trig::IdentityVerdict squares =
      context_.decide(GiNaC::pow(GiNaC::cos(value), 2) * sin2_a * sin2_b, GiNaC::pow(numerator, 2));
  const std::string sides = arc_label(vertex, a) + " and " + arc_label(vertex, b);
  if (squares.verdict() == Verdict::refuted) {
    return ResultMaker::claim(what, kind, position, squares,
                              "cos^2(" + shown + ") sin^2 " + arc_label(vertex, a) + " sin^2 " +
                                  arc_label(vertex, b) + " against the square of " + cosines);
  }
  return ResultMaker::claim(what, kind, position, Verdict::unproved,
                            squares.proved() ? "the construction gives the angle as " + shown +
                                                   " or its supplement; claim the "
                                                   "sides " +
                                                   sides + " to tell which"
                                             : "the angle could not be decided without the sides " +
                                                   sides + ": " + squares.reason());
}

ClaimResult SphericalChecker::check_pole(const Claim& c) const {
  const std::string& pole = c.points[0].text;
  std::string equator;
  for (std::size_t i = 1; i < c.points.size(); ++i)
    equator += (i > 1 ? " " : "") + c.points[i].text;
  const std::string what = pole + " is a pole of the great circle through " + equator;
  ClaimResult claim = ResultMaker::claim(what, ClaimKind::pole, c.position, Verdict::proved,
                                         "each point is 90° from " + pole);
  for (std::size_t i = 1; i < c.points.size(); ++i) {
    const trig::IdentityVerdict v = context_.decide(dot(pole, c.points[i].text), 0);
    if (!v.proved()) {
      ResultMaker::combine(claim, ResultMaker::claim("", ClaimKind::pole, c.position, v,
                                                     "cos " + pole + c.points[i].text + " = 0"));
    }
  }
  return claim;
}

// The hypotheses of the rule and the instance it gives from the claims.
void SphericalChecker::check_rule(const SphericalStep& s, const std::string& a,
                                  const std::string& b, const std::string& vertex,
                                  std::vector<ClaimResult>& claims) const {
  const auto rule = sphere::rule_from_name(s.rule.text);
  const auto instance_claim = [&](const std::optional<ex>& expected, const std::string& how,
                                  Verdict without = Verdict::refuted) {
    const std::string what = "instance " + context_.show(s.instance.value) + " is the " +
                             s.rule.text + " rule applied to the claims";
    if (!expected) {
      claims.push_back(
          ResultMaker::claim(what, ClaimKind::instance, s.instance.position, without, how));
      return;
    }
    if (expected->is_equal(s.instance.value)) {
      claims.push_back(ResultMaker::claim(what, ClaimKind::instance, s.instance.position,
                                          Verdict::proved,
                                          how + " gives " + context_.show(*expected)));
      return;
    }
    const trig::IdentityVerdict v = context_.decide(s.instance, *expected);
    ClaimResult c = ResultMaker::claim(
        what, ClaimKind::instance, s.instance.position,
        v.proved() ? Verdict::unproved : Verdict::refuted,
        how + " gives " + context_.show(*expected) +
            (v.proved() ? ", equal in value to the instance written but not the same formula"
                        : ", not the instance written"),
        v.proved() ? std::nullopt : v.counterexample());
    ResultMaker::set_suggestion(c, context_.show(*expected));
    claims.push_back(std::move(c));
  };
  const auto side = [&](const std::string& p, const std::string& q) -> std::optional<ex> {
    if (const Claim* c = find_arc(s, p, q)) return c->value->value;
    return std::nullopt;
  };
  const auto missing = [&](const std::string& p, const std::string& q) {
    return "the step does not claim the side " + arc_label(p, q) + " the rule needs";
  };

  if (!rule) {
    claims.push_back(ResultMaker::claim("rule " + s.rule.text, ClaimKind::hypothesis,
                                        s.rule.position, Verdict::unproved, "unknown rule"));
    return;
  }
  switch (*rule) {
    case sphere::Rule::right_triangle: {
      const trig::IdentityVerdict v = context_.decide(dot(a, b), dot(vertex, a) * dot(vertex, b));
      const std::string what =
          "right angle at " + vertex + ", opposite the hypotenuse " + arc_label(a, b);
      ClaimResult hypothesis =
          ResultMaker::claim(what, ClaimKind::hypothesis, s.rule.position, v,
                             "cos " + arc_label(a, b) + " = cos " + arc_label(vertex, a) + " cos " +
                                 arc_label(vertex, b) + " in the construction");
      if (hypothesis.verdict() == Verdict::refuted) {
        if (auto fix = suggest_rule(s, a, b, vertex)) ResultMaker::set_suggestion(hypothesis, *fix);
      } else if (!states_right_angle(s, a, vertex, b)) {
        // A true premise the step does not state is not a proof of the step.
        hypothesis = ResultMaker::claim(
            what, ClaimKind::hypothesis, s.rule.position, Verdict::unproved,
            "the right angle at " + vertex + " is the rule's hypothesis but is not stated: add a " +
                "right-angle claim" + (v.proved() ? " (the construction proves it)" : ""));
        if (v.proved()) {
          ResultMaker::set_suggestion(
              hypothesis, "right-angle = [\"" + a + "\", \"" + vertex + "\", \"" + b + "\"]");
        }
        // A right angle claimed at the wrong vertex is the one mistake here.
        for (const auto& c : claims) {
          if (c.kind() == ClaimKind::right_angle && c.verdict() != Verdict::proved) {
            ResultMaker::set_consequence(hypothesis, c.what());
            break;
          }
        }
      }
      claims.push_back(std::move(hypothesis));
      const auto leg1 = side(vertex, a), leg2 = side(vertex, b);
      if (!leg1 || !leg2) {
        instance_claim(std::nullopt, missing(vertex, !leg1 ? a : b));
      } else {
        instance_claim(sphere::right_triangle(*leg1, *leg2),
                       "cos c = cos a cos b with legs " + arc_label(vertex, a) + " = " +
                           context_.show_angle(*leg1) + ", " + arc_label(vertex, b) + " = " +
                           context_.show_angle(*leg2));
      }
      return;
    }
    case sphere::Rule::law_of_cosines: {
      const Claim* angle = find_angle(s, vertex, a, b);
      if (angle == nullptr) {
        // Not stated: the rule cannot be applied, but nothing claimed is false.
        claims.push_back(ResultMaker::claim(
            "the angle used is at " + vertex + ", opposite the side " + arc_label(a, b),
            ClaimKind::hypothesis, s.rule.position, Verdict::unproved,
            "the angle at " + vertex + " between " + arc_label(vertex, a) + " and " +
                arc_label(vertex, b) +
                " is the rule's hypothesis but is not stated: add an angle claim",
            std::nullopt, "angle = [\"" + a + "\", \"" + vertex + "\", \"" + b + "\"]"));
        instance_claim(std::nullopt, "no angle at " + vertex + " is claimed", Verdict::unproved);
        return;
      }
      if (!same_pair(angle->points[0].text, angle->points[2].text, a, b)) {
        claims.push_back(ResultMaker::claim(
            "the angle used is at " + vertex + ", opposite the side " + arc_label(a, b),
            ClaimKind::hypothesis, s.rule.position, Verdict::refuted,
            "the law of cosines for " + arc_label(a, b) + " needs the angle at " + vertex +
                " between " + arc_label(vertex, a) + " and " + arc_label(vertex, b) +
                (angle != nullptr
                     ? ", not the angle " + angle->points[0].text + vertex + angle->points[2].text
                     : ", and the step claims none")));
        instance_claim(std::nullopt, "no angle at " + vertex + " is claimed");
        return;
      }
      claims.push_back(ResultMaker::claim(
          "the angle used is at " + vertex + ", opposite the side " + arc_label(a, b),
          ClaimKind::hypothesis, s.rule.position, Verdict::proved,
          "the claimed angle " + angle->points[0].text + vertex + angle->points[2].text +
              " is enclosed by the sides " + arc_label(vertex, a) + " and " +
              arc_label(vertex, b)));
      const ex angle_value =
          angle->kind == Claim::Kind::right_angle ? right_angle : angle->value->value;
      const auto s1 = side(vertex, a), s2 = side(vertex, b);
      if (!s1 || !s2) {
        instance_claim(std::nullopt, missing(vertex, !s1 ? a : b));
      } else {
        instance_claim(sphere::law_of_cosines(*s1, *s2, angle_value),
                       "cos a = cos b cos c + sin b sin c cos A with " + arc_label(vertex, a) +
                           " = " + context_.show_angle(*s1) + ", " + arc_label(vertex, b) + " = " +
                           context_.show_angle(*s2) + ", angle " +
                           context_.show_angle(angle_value));
      }
      return;
    }
    case sphere::Rule::arc_sum:
    case sphere::Rule::arc_difference: {
      trig::Budget budget(context_.options().work_units);
      const ex det = sphere::triple(construction_.point(a), construction_.point(b),
                                    construction_.point(vertex), budget);
      const trig::IdentityVerdict v = context_.decide(det, 0);
      const std::string circle = a + ", " + b + " and " + vertex + " lie on one great circle";
      if (v.verdict() != Verdict::refuted && !states_great_circle(s, {a, b, vertex})) {
        ClaimResult hypothesis = ResultMaker::claim(
            circle, ClaimKind::hypothesis, s.rule.position, Verdict::unproved,
            "that " + circle +
                " is the rule's hypothesis but is not stated: add a pole claim whose equator "
                "holds all three");
        if (v.proved()) {
          if (auto pole = pole_of(a, b, vertex)) {
            ResultMaker::set_suggestion(hypothesis, "pole = \"" + *pole + "\", equator = [\"" + a +
                                                        "\", \"" + b + "\", \"" + vertex + "\"]");
          }
        }
        claims.push_back(std::move(hypothesis));
      } else {
        claims.push_back(ResultMaker::claim(circle, ClaimKind::hypothesis, s.rule.position, v,
                                            "det(" + a + ", " + b + ", " + vertex + ") = 0"));
      }
      const bool sum = *rule == sphere::Rule::arc_sum;
      // sum: AB = AC + CB; difference: AB = AC - BC (B between A and C),
      // with the roles of A and B taken whichever way the claims allow.
      std::optional<ex> expected;
      std::optional<ex> arc;  // AC + CB or AC - BC, for the betweenness
      std::string how;
      std::string order;
      for (const auto& [p, q] : {std::pair{a, b}, std::pair{b, a}}) {
        const auto pc = side(p, vertex), qc = side(q, vertex);
        if (pc && qc) {
          arc = sum ? *pc + *qc : *pc - *qc;
          expected = sum ? sphere::arc_sum(*pc, *qc) : sphere::arc_difference(*pc, *qc);
          how = std::string(sum ? "arcs add: " : "arcs subtract: ") + arc_label(a, b) + " = " +
                arc_label(p, vertex) + (sum ? " + " : " - ") + arc_label(q, vertex);
          order = sum ? vertex + " lies between " + p + " and " + q
                      : q + " lies between " + p + " and " + vertex;
          if (expected->is_equal(s.instance.value)) break;
        }
      }
      if (arc) claims.push_back(betweenness(s, a, b, *arc, order, claims));
      if (!expected) {
        instance_claim(std::nullopt, "the step must claim the arcs " + arc_label(a, vertex) +
                                         " and " + arc_label(b, vertex));
      } else {
        instance_claim(expected, how);
      }
      return;
    }
  }
}

// Whether the step claims the right angle at `vertex` between a and b: a
// right-angle claim, or an angle claim of exactly 90 degrees.
bool SphericalChecker::states_right_angle(const SphericalStep& s, const std::string& a,
                                          const std::string& vertex, const std::string& b) const {
  const Claim* c = find_angle(s, vertex, a, b);
  if (c == nullptr || !same_pair(c->points[0].text, c->points[2].text, a, b)) return false;
  return c->kind == Claim::Kind::right_angle || (c->value && c->value->value.is_equal(right_angle));
}

// Whether a pole claim of the step puts every one of `points` on its equator.
bool SphericalChecker::states_great_circle(const SphericalStep& s,
                                           const std::vector<std::string>& points) const {
  for (const auto& c : s.claims) {
    if (c.kind != Claim::Kind::pole) continue;
    std::set<std::string> equator;
    for (std::size_t i = 1; i < c.points.size(); ++i) equator.insert(c.points[i].text);
    if (std::all_of(points.begin(), points.end(),
                    [&](const std::string& p) { return equator.count(p) != 0; }))
      return true;
  }
  return false;
}

// A point of the construction 90 degrees from each of a, b, c, if any.
std::optional<std::string> SphericalChecker::pole_of(const std::string& a, const std::string& b,
                                                     const std::string& c) const {
  for (const auto& p : construction_.names()) {
    if (p == a || p == b || p == c) continue;
    if (context_.decide(dot(p, a), 0).proved() && context_.decide(dot(p, b), 0).proved() &&
        context_.decide(dot(p, c), 0).proved())
      return p;
  }
  return std::nullopt;
}

// The betweenness the arc rules assume (AB = AC + CB needs C between A and
// B): stated by the step's claim of the arc AB with the value `arc`, which
// is then itself checked against the construction as a side.
ClaimResult SphericalChecker::betweenness(const SphericalStep& s, const std::string& a,
                                          const std::string& b, const ex& arc,
                                          const std::string& order,
                                          const std::vector<ClaimResult>& claims) const {
  const std::string shown = context_.show_angle(arc);
  const Claim* claimed = find_arc(s, a, b);
  if (claimed == nullptr) {
    ClaimResult c = ResultMaker::claim(
        order, ClaimKind::hypothesis, s.rule.position, Verdict::unproved,
        "that " + order + " is the rule's hypothesis but is not stated: claim the arc " +
            arc_label(a, b) + " = " + shown);
    if (arc_holds(a, b, arc)) {
      ResultMaker::set_suggestion(c,
                                  "arc = [\"" + a + "\", \"" + b + "\"], value = '" + shown + "'");
    }
    return c;
  }
  // Another value for AB is checked as a side on its own; it does not state
  // the order the rule needs.
  // The claimed value is the user's: expand it within the bound.
  const auto difference = expr::bounded_expand(claimed->value->value - arc);
  const bool same = difference && difference->is_zero();
  ClaimResult c = ResultMaker::claim(
      order, ClaimKind::hypothesis, claimed->position, same ? Verdict::proved : Verdict::unproved,
      same ? "the step claims the arc " + arc_label(a, b) + " = " + shown
           : "the step claims the arc " + arc_label(a, b) + " = " +
                 context_.show_angle(claimed->value->value) + ", not " + shown);
  // A wrong value of AB fails as a side; the order then follows from it.
  for (const auto& side : claims) {
    if (!same && side.kind() == ClaimKind::side && side.position() == claimed->position &&
        side.verdict() != Verdict::proved) {
      ResultMaker::set_consequence(c, side.what());
    }
  }
  return c;
}

StepResult SphericalChecker::check_step(const SphericalStep& s,
                                        std::optional<ClaimResult> structure) const {
  std::vector<ClaimResult> claims;
  if (structure) claims.push_back(std::move(*structure));
  const std::string result_text = context_.show(s.result.value);
  if (!built_) {
    claims.push_back(ResultMaker::claim("construction", ClaimKind::structure, s.position,
                                        Verdict::unproved, "the construction was not built"));
    return ResultMaker::step(s.id.text, s.equation, s.target.text, result_text, s.position,
                             std::move(claims));
  }
  // Structure: the arc is the target's, and a side of the triangle.
  const int row = s.target.text[1] - '1';
  const int column = s.target.text[2] - '1';
  const std::string& new_axis = model_.new_axes[static_cast<std::size_t>(row)].text;
  const std::string& old_axis = model_.old_axes[static_cast<std::size_t>(column)].text;
  const std::string& a = s.arc[0].text;
  const std::string& b = s.arc[1].text;
  const bool arc_fits = same_pair(a, b, new_axis, old_axis);
  ClaimResult target = ResultMaker::claim(
      "arc " + arc_label(a, b) + " is the target " + s.target.text, ClaimKind::structure,
      s.arc[0].position, arc_fits ? Verdict::proved : Verdict::refuted,
      s.target.text + " is the cosine of the arc from " + new_axis + " to " + old_axis +
          (arc_fits ? "" : ", not " + arc_label(a, b)));
  if (!arc_fits) {
    if (auto fix = suggest_target(s)) ResultMaker::set_suggestion(target, *fix);
  }
  claims.push_back(std::move(target));
  std::vector<std::string> others;
  for (const auto& v : s.triangle)
    if (v.text != a && v.text != b) others.push_back(v.text);
  const bool in_triangle = others.size() == 1;
  claims.push_back(ResultMaker::claim(
      "arc " + arc_label(a, b) + " is a side of the triangle", ClaimKind::structure,
      s.triangle.front().position, in_triangle ? Verdict::proved : Verdict::refuted,
      in_triangle ? "the third vertex is " + others.front()
                  : "the triangle must have both ends of the arc as vertices"));

  for (const auto& c : s.claims) {
    switch (c.kind) {
      case Claim::Kind::arc:
        claims.push_back(check_arc(s, c));
        break;
      case Claim::Kind::angle:
      case Claim::Kind::right_angle:
        claims.push_back(check_angle(s, c));
        break;
      case Claim::Kind::pole:
        claims.push_back(check_pole(c));
        break;
    }
  }
  if (in_triangle) check_rule(s, a, b, others.front(), claims);

  const std::string instance_text = context_.show(s.instance.value);
  ClaimResult simplification = ResultMaker::claim("instance " + instance_text + " = " + result_text,
                                                  ClaimKind::simplification, s.result.position,
                                                  context_.decide(s.instance, s.result));
  if (simplification.verdict() == Verdict::refuted) {
    if (auto fix = suggest_result(s)) ResultMaker::set_suggestion(simplification, *fix);
  }
  claims.push_back(std::move(simplification));
  const ex cosine = dot(new_axis, old_axis);
  claims.push_back(
      ResultMaker::claim("result = cos " + arc_label(new_axis, old_axis) + " in the construction",
                         ClaimKind::geometry, s.result.position, context_.decide(s.result, cosine),
                         "the construction gives " + context_.show(cosine)));
  claims.push_back(reference_claim(context_, reference_, s.target.text,
                                   static_cast<std::size_t>(row), static_cast<std::size_t>(column),
                                   s.result.value, s.result.position));
  return ResultMaker::step(s.id.text, s.equation, s.target.text, result_text, s.position,
                           std::move(claims));
}

}  // namespace dc::kernel::detail

// The rule of a spherical step (docs/architecture.md, "Where a change goes"):
// its hypotheses against the construction and the instance it gives from
// the step's claims, with the betweenness the arc rules assume.

#include <algorithm>
#include <optional>
#include <set>

#include "expr/bounded_expand.hpp"
#include "kernel/result_maker.hpp"
#include "kernel/spherical.hpp"
#include "sphere/rules.hpp"
#include "trig/budget.hpp"

namespace dc::kernel::detail {

using derivation::Claim;
using derivation::SphericalStep;
using GiNaC::ex;
using trig::Verdict;

namespace {
const ex right_angle = GiNaC::Pi / 2;
}  // namespace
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

}  // namespace dc::kernel::detail

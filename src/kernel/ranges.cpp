#include "kernel/ranges.hpp"

#include <map>
#include <stdexcept>

#include "kernel/degrees.hpp"
#include "trig/angles.hpp"
#include "trig/outside_fragment.hpp"

namespace dc::kernel::detail {
namespace {

// A linear function sum_k c_k angle_k + c_0 pi, everything in units of pi.
struct Linear {
  std::vector<cln::cl_RA> coefficients;  ///< per box bound
  cln::cl_RA constant = 0;
};

std::optional<Linear> linear_in_box(const GiNaC::ex& value, const AngleBox& box) {
  trig::LinearAngle angle;
  try {
    angle = trig::linear_angle(value);
  } catch (const trig::OutsideFragment&) {
    return std::nullopt;
  }
  Linear f;
  f.constant = angle.pi_multiple;
  f.coefficients.assign(box.bounds.size(), 0);
  for (const auto& [symbol, coefficient] : angle.terms) {
    bool found = false;
    for (std::size_t k = 0; k < box.bounds.size(); ++k) {
      if (box.bounds[k].symbol.is_equal(symbol)) {
        // An angle symbol x is x/pi units of pi.
        f.coefficients[k] = coefficient;
        found = true;
      }
    }
    if (!found) return std::nullopt;
  }
  return f;
}

// Symbol values are in units of pi too; the linear form has symbol
// coefficients per radian, so a value v (units of pi) of symbol k
// contributes c_k * v.
cln::cl_RA evaluate(const Linear& f, const std::vector<cln::cl_RA>& point) {
  cln::cl_RA sum = f.constant;
  for (std::size_t k = 0; k < point.size(); ++k) sum = sum + f.coefficients[k] * point[k];
  return sum;
}

// The corner minimizing (or maximizing) f.
std::vector<cln::cl_RA> extreme_corner(const Linear& f, const AngleBox& box, bool maximize) {
  std::vector<cln::cl_RA> corner;
  for (std::size_t k = 0; k < box.bounds.size(); ++k) {
    const bool upper = (cln::plusp(f.coefficients[k])) == maximize;
    corner.push_back(upper ? box.bounds[k].upper : box.bounds[k].lower);
  }
  return corner;
}

trig::Counterexample witness_at(const AngleBox& box, const std::vector<cln::cl_RA>& point,
                                const cln::cl_RA& value, const cln::cl_RA& bound) {
  trig::Counterexample c;
  for (std::size_t k = 0; k < box.bounds.size(); ++k) {
    trig::AngleValue a;
    a.name = box.bounds[k].symbol.get_name();
    a.degrees = degrees_text(point[k]);
    c.angles.push_back(a);
  }
  c.left_value = degrees_text(value) + "°";
  c.right_value = degrees_text(bound) + "°";
  return c;
}

}  // namespace

std::map<std::string, std::pair<GiNaC::numeric, GiNaC::numeric>> AngleBox::degrees() const {
  std::map<std::string, std::pair<GiNaC::numeric, GiNaC::numeric>> result;
  for (const auto& b : bounds) {
    result[b.symbol.get_name()] = {GiNaC::numeric(cln::cl_N(b.lower * 180)),
                                   GiNaC::numeric(cln::cl_N(b.upper * 180))};
  }
  return result;
}

AngleBox angle_box(const derivation::Derivation& d) {
  AngleBox box;
  for (const auto& angle : d.angles) {
    const auto problem = [&](DomainProblem::Kind kind) {
      return BadDomain(DomainProblem{kind, angle.name.text});
    };
    const auto bound = [&](const derivation::Expression& e) {
      trig::LinearAngle l;
      try {
        l = trig::linear_angle(e.value);
      } catch (const trig::OutsideFragment&) {
        throw problem(DomainProblem::Kind::not_pi_linear);
      }
      if (!l.terms.empty()) throw problem(DomainProblem::Kind::not_constant);
      return l.pi_multiple;
    };
    const auto symbol = d.symbols->find(angle.name.text);
    if (!symbol) throw problem(DomainProblem::Kind::undeclared);
    AngleBox::Bound b{*symbol, bound(angle.lower), bound(angle.upper)};
    if (!(b.lower < b.upper)) throw problem(DomainProblem::Kind::empty);
    box.bounds.push_back(b);
  }
  return box;
}

RangeCheck check_range(const GiNaC::ex& value, const AngleBox& box, bool strict) {
  RangeCheck result;
  result.facts.strict = strict;
  const auto f = linear_in_box(value, box);
  if (!f) return result;
  const auto low_corner = extreme_corner(*f, box, false);
  const auto high_corner = extreme_corner(*f, box, true);
  const cln::cl_RA low = evaluate(*f, low_corner);
  const cln::cl_RA high = evaluate(*f, high_corner);
  result.facts.linear = true;
  result.facts.low = low;
  result.facts.high = high;
  const bool constant = low == high;
  // Over the open box a non-constant linear function takes exactly the open
  // interval between its corner values; a constant takes its one value.
  const bool below = constant ? (strict ? !cln::plusp(low) : cln::minusp(low)) : cln::minusp(low);
  const bool above = constant ? (strict ? !(high < 1) : high > 1) : high > 1;
  if (!below && !above) {
    result.verdict = trig::Verdict::proved;
    return result;
  }
  result.verdict = trig::Verdict::refuted;
  // A point strictly inside the box where the bound is broken: along the
  // segment from the centre to the offending corner, past the crossing.
  const cln::cl_RA bound = below ? cln::cl_RA(0) : cln::cl_RA(1);
  const auto& corner = below ? low_corner : high_corner;
  std::vector<cln::cl_RA> centre;
  for (const auto& b : box.bounds) centre.push_back((b.lower + b.upper) / 2);
  const cln::cl_RA at_centre = evaluate(*f, centre);
  const cln::cl_RA at_corner = evaluate(*f, corner);
  cln::cl_RA t = 0;  // a constant fails everywhere: the centre will do
  if (at_centre != at_corner) {
    const cln::cl_RA crossing = (at_centre - bound) / (at_centre - at_corner);
    t = crossing < 0 ? cln::cl_RA(1) / 2 : (crossing + 1) / 2;
    if (t > 1) t = 1;
  }
  std::vector<cln::cl_RA> point;
  for (std::size_t k = 0; k < centre.size(); ++k)
    point.push_back(centre[k] + t * (corner[k] - centre[k]));
  result.witness = witness_at(box, point, evaluate(*f, point), bound);
  return result;
}

}  // namespace dc::kernel::detail

#include "trig/counterexample.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <vector>

#include <cln/float.h>
#include <cln/integer_io.h>
#include <cln/rational_io.h>
#include <cln/real.h>

#include "trig/exact_constants.hpp"
#include "trig/ginac_values.hpp"

namespace dc::trig::detail {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

constexpr int shown_digits = 50;
constexpr long working_digits = 60;
constexpr long max_working_digits = 3840;
constexpr std::size_t max_attempts_per_phase = 64;

// Multipliers k of 15 degrees tried when a symbol has no domain: 30, 45, 60,
// 15, 75, 120, 135, 150, 105, 165 degrees, then the quarter turns, where a
// side may be defined only (sqrt(sin(x) - 1) at 90 degrees); for a base
// angle x/m, times m.
const std::vector<long> free_multiples{2, 3, 4, 1, 5, 8, 9, 10, 7, 11, 6, 18, 0, 12};
// tan(u/2) at rational points of the unit circle: cos u, sin u rational.
const std::vector<std::pair<long, long>> circle_points{{1, 2}, {1, 3}, {2, 3}, {1, 4}, {3, 4},
                                                       {2, 5}, {3, 5}, {1, 5}, {4, 5}, {2, 7}};

// One symbol's value at a candidate point.
struct Value {
  bool circle = false;  ///< false: `degrees` exactly; true: x = 2 m atan(t)
  cln::cl_RA degrees = 0;
  cln::cl_RA t = 0;
  bool plain = false;  ///< a bare symbol's value, the number `degrees` itself
};

// Values of a symbol that is only bare (never in an angle), tried after the
// others: a radicand such as x^2 + 1 is exact at rational x only.
const std::vector<std::pair<long, long>> plain_values{{1, 2}, {2, 1},  {3, 1},  {1, 3},
                                                      {1, 1}, {-1, 2}, {-2, 1}, {0, 1}};

struct SymbolInfo {
  explicit SymbolInfo(GiNaC::symbol s) : symbol(std::move(s)) {}
  GiNaC::symbol symbol;
  cln::cl_I divisor = 1;  ///< m when the symbol is an angle (base angle x/m)
  bool angle = false;
  bool bare = false;
  std::vector<Value> nice;    ///< multiples of 15 m degrees
  std::vector<Value> circle;  ///< rational points of the unit circle
  std::vector<Value> plain;   ///< rational values of a bare-only symbol
};

class ScopedDigits {
 public:
  explicit ScopedDigits(long digits) : saved_(GiNaC::Digits) { GiNaC::Digits = digits; }
  ~ScopedDigits() { GiNaC::Digits = saved_; }
  ScopedDigits(const ScopedDigits&) = delete;
  ScopedDigits& operator=(const ScopedDigits&) = delete;

 private:
  long saved_;
};

ex value_in_radians(const SymbolInfo& s, const Value& v) {
  if (v.plain) return numeric(cln::cl_N(v.degrees));
  if (!v.circle) return numeric(cln::cl_N(v.degrees)) * GiNaC::Pi / 180;
  return 2 * numeric(cln::cl_N(s.divisor)) * GiNaC::atan(ex(numeric(cln::cl_N(v.t))));
}

std::optional<numeric> evaluate(const ex& e, const GiNaC::exmap& point) {
  try {
    const ex value = e.subs(point).evalf();
    if (!GiNaC::is_a<numeric>(value) || !GiNaC::ex_to<numeric>(value).is_real())
      return std::nullopt;
    return GiNaC::ex_to<numeric>(value);
  } catch (const std::exception&) {
    return std::nullopt;  // a pole at this point
  }
}

std::vector<Value> domain_multiples(const cln::cl_I& m, const std::pair<numeric, numeric>& range) {
  // Multiples of 15 m degrees strictly inside (lo, hi), nearest the middle first.
  const cln::cl_RA step = 15 * m;
  const cln::cl_RA lo = rational_of(range.first), hi = rational_of(range.second);
  const cln::cl_RA middle = (lo + hi) / 2;
  std::vector<Value> values;
  for (cln::cl_I k = cln::floor1(lo / step) + 1; k * step < hi && values.size() < 24; k = k + 1) {
    values.push_back({false, k * step, 0});
  }
  std::sort(values.begin(), values.end(), [&](const Value& a, const Value& b) {
    return cln::abs(a.degrees - middle) < cln::abs(b.degrees - middle);
  });
  return values;
}

std::vector<SymbolInfo> symbols_of(const AngleBasis& basis, const DegreeDomain& domain,
                                   bool inside_domain) {
  std::map<std::string, SymbolInfo> by_name;
  for (const auto& a : basis.angles()) {
    SymbolInfo& s = by_name.try_emplace(a.symbol.get_name(), SymbolInfo{a.symbol}).first->second;
    s.angle = true;
    s.divisor = a.divisor;
  }
  for (const ex& v : basis.free_variables()) {
    if (!GiNaC::is_a<GiNaC::symbol>(v)) continue;
    const auto& sym = GiNaC::ex_to<GiNaC::symbol>(v);
    by_name.try_emplace(sym.get_name(), SymbolInfo{sym}).first->second.bare = true;
  }
  std::vector<SymbolInfo> result;
  for (auto& [name, s] : by_name) {
    auto d = domain.find(name);
    if (d != domain.end()) s.nice = domain_multiples(s.divisor, d->second);
    const bool confined = inside_domain && d != domain.end();
    if (!confined) {
      for (long k : free_multiples) s.nice.push_back({false, cln::cl_RA(15 * k) * s.divisor, 0});
    }
    if (s.bare && !s.angle && d == domain.end()) {
      for (const auto& [p, q] : plain_values)
        s.plain.push_back({false, cln::cl_RA(p) / q, 0, true});
    }
    for (const auto& [p, q] : circle_points) {
      Value v{true, 0, cln::cl_RA(p) / q};
      if (d != domain.end()) {
        // Keep points whose angle 2 m atan(t) lies inside the domain.
        const ScopedDigits digits(20);
        const double deg = GiNaC::ex_to<numeric>(value_in_radians(s, v).evalf()).to_double() * 180 /
                           3.14159265358979323846;
        if (!(deg > d->second.first.to_double() && deg < d->second.second.to_double())) continue;
      }
      s.circle.push_back(v);
    }
    if (s.circle.empty() && !confined) s.circle.push_back({true, 0, cln::cl_RA(1) / 2});
    result.push_back(std::move(s));
  }
  return result;
}

// The attempt-th combination, mixed radix, each symbol offset so that the
// first attempts give different symbols different values.
std::vector<Value> combination(const std::vector<const std::vector<Value>*>& lists,
                               std::size_t attempt) {
  std::vector<Value> point;
  std::size_t rest = attempt;
  for (std::size_t i = 0; i < lists.size(); ++i) {
    const std::size_t n = lists[i]->size();
    point.push_back((*lists[i])[(rest % n + i) % n]);
    rest /= n;
  }
  return point;
}

std::size_t combinations(const std::vector<const std::vector<Value>*>& lists) {
  std::size_t total = 1;
  for (const auto* l : lists) {
    total *= l->size();
    if (total >= max_attempts_per_phase) return max_attempts_per_phase;
  }
  return total;
}

Surd surd_power(const Surd& base, std::uint32_t n) {
  Surd result(1);
  Surd square = base;
  while (n > 0) {
    if (n & 1u) result = result * square;
    n >>= 1;
    if (n > 0) square = square * square;
  }
  return result;
}

enum class Sign { negative, zero, positive, unknown };

// Exact value of p at the point, as a polynomial in pi (bare symbols are
// rational multiples of pi there), by power of pi.
// The exact nonnegative roots at the point, by free slot (nullopt for a
// slot that is not a root).
using RootValues = std::vector<std::optional<Surd>>;

std::map<std::uint64_t, Surd> value_at(const AngleBasis& basis, const TrigPoly& p,
                                       const std::vector<SymbolInfo>& symbols,
                                       const std::vector<Value>& point, const RootValues& roots) {
  const PolyRing ring = basis.ring();
  std::vector<std::pair<Surd, Surd>> angle_values;
  for (const auto& a : basis.angles()) {
    for (std::size_t i = 0; i < symbols.size(); ++i) {
      if (!symbols[i].symbol.is_equal(a.symbol)) continue;
      const Value& v = point[i];
      if (v.circle) {
        const cln::cl_RA t2 = v.t * v.t;
        angle_values.emplace_back(Surd((1 - t2) / (1 + t2)), Surd(2 * v.t / (1 + t2)));
      } else {
        // The base angle x/m in units of pi/12 = 15 degrees.
        const cln::cl_RA twelfths = v.degrees / (a.divisor * 15);
        const cln::cl_I j = cln::the<cln::cl_I>(twelfths);
        angle_values.emplace_back(cos_pi_twelfths(j), sin_pi_twelfths(j));
      }
    }
  }
  // Bare symbol values: a rational times pi (a plain value: times 1).
  std::vector<std::pair<Surd, std::uint32_t>> free_value;
  for (const ex& v : basis.free_variables()) {
    if (!GiNaC::is_a<GiNaC::symbol>(v)) {
      free_value.emplace_back(Surd(1), 1);
      continue;
    }
    for (std::size_t i = 0; i < symbols.size(); ++i) {
      if (!v.is_equal(symbols[i].symbol)) continue;
      if (point[i].plain) {
        free_value.emplace_back(Surd(point[i].degrees), 0);
      } else {
        free_value.emplace_back(Surd(point[i].degrees / 180), 1);
      }
    }
  }
  for (std::size_t j = free_value.size(); j < ring.free_variables; ++j) {
    free_value.emplace_back(j < roots.size() && roots[j] ? *roots[j] : Surd(0), 0);
  }
  std::map<std::uint64_t, Surd> by_pi_power;
  for (const auto& [m, c] : p.terms()) {
    Surd value = c;
    for (std::size_t a = 0; a < ring.angles; ++a) {
      value = value * surd_power(angle_values[a].first, m[a] >> 1);
      if (m[a] & 1u) value = value * angle_values[a].second;
    }
    std::uint64_t pi_power = 0;
    for (std::size_t j = 0; j < ring.free_variables; ++j) {
      const std::uint32_t e = m[ring.angles + j];
      if (e == 0) continue;
      pi_power += std::uint64_t{e} * free_value[j].second;
      value = value * surd_power(free_value[j].first, e);
    }
    by_pi_power[pi_power] += value;
  }
  for (auto it = by_pi_power.begin(); it != by_pi_power.end();) {
    it = it->second.is_zero() ? by_pi_power.erase(it) : std::next(it);
  }
  return by_pi_power;
}

bool nonzero_at(const AngleBasis& basis, const TrigPoly& p, const std::vector<SymbolInfo>& symbols,
                const std::vector<Value>& point, const RootValues& roots) {
  return !value_at(basis, p, symbols, point, roots).empty();
}

// The sign of p at the point: exact zero, else the sign of the exact value
// (a number of Q(sqrt 2, sqrt 3, ...), nonzero) read at 60 digits, which
// cannot be wrong for a value this far from 0; unknown with powers of pi.
Sign sign_at(const AngleBasis& basis, const TrigPoly& p, const std::vector<SymbolInfo>& symbols,
             const std::vector<Value>& point, const RootValues& roots) {
  const auto values = value_at(basis, p, symbols, point, roots);
  if (values.empty()) return Sign::zero;
  if (values.size() != 1 || values.begin()->first != 0) return Sign::unknown;
  const ScopedDigits digits(working_digits);
  const ex v = values.begin()->second.to_ex().evalf();
  if (!GiNaC::is_a<numeric>(v)) return Sign::unknown;
  const numeric n = GiNaC::ex_to<numeric>(v);
  if (GiNaC::abs(n) < GiNaC::pow(numeric(10), -(working_digits - 10))) return Sign::unknown;
  return n.is_positive() ? Sign::positive : Sign::negative;
}

// The nonnegative root of each adjoined square at the point, when it is a
// rational's root (exact in Q(sqrt 2, sqrt 3, ...)); nullopt otherwise.
std::optional<RootValues> roots_at(const AngleBasis& basis, const PointConditions& conditions,
                                   const std::vector<SymbolInfo>& symbols,
                                   const std::vector<Value>& point, Budget& budget) {
  RootValues roots(basis.ring().free_variables);
  for (const auto& [slot, square] : conditions.roots) {
    budget.charge(square->size() + 1, "the counterexample search");
    const auto value = value_at(basis, *square, symbols, point, {});
    if (value.empty()) {
      roots[slot] = Surd(0);
      continue;
    }
    if (value.size() != 1 || value.begin()->first != 0) return std::nullopt;
    const Surd& v = value.begin()->second;
    if (!v.is_rational() || cln::minusp(v.rational_part())) return std::nullopt;
    roots[slot] = Surd::square_root(v.rational_part());
  }
  return roots;
}

bool satisfies(const AngleBasis& basis, const PointConditions& conditions,
               const std::vector<SymbolInfo>& symbols, const std::vector<Value>& point,
               Budget& budget) {
  const std::optional<RootValues> roots = roots_at(basis, conditions, symbols, point, budget);
  if (!roots) return false;
  for (const TrigPoly* p : conditions.nonzero) {
    budget.charge(p->size() + 1, "the counterexample search");
    if (!nonzero_at(basis, *p, symbols, point, *roots)) return false;
  }
  for (const TrigPoly* p : conditions.nonnegative) {
    budget.charge(p->size() + 1, "the counterexample search");
    const Sign sign = sign_at(basis, *p, symbols, point, *roots);
    if (sign != Sign::zero && sign != Sign::positive) return false;
  }
  for (const TrigPoly* p : conditions.positive) {
    budget.charge(p->size() + 1, "the counterexample search");
    if (sign_at(basis, *p, symbols, point, *roots) != Sign::positive) return false;
  }
  return true;
}

std::string degrees_text(const SymbolInfo& s, const Value& v, bool* exact) {
  if (!v.circle && !v.plain) {
    *exact = true;
    std::ostringstream out;
    const cln::cl_RA d = v.degrees;
    if (cln::denominator(d) == 1) {
      out << d;
    } else {
      const ScopedDigits digits(30);
      out << format_significant(numeric(cln::cl_N(d)), 15);
    }
    return out.str();
  }
  *exact = false;
  const ScopedDigits digits(30);
  const numeric deg = GiNaC::ex_to<numeric>((value_in_radians(s, v) * 180 / GiNaC::Pi).evalf());
  // 12 decimals: round(deg * 10^12) / 10^12.
  const numeric scaled = GiNaC::ex_to<numeric>(GiNaC::ex(deg * numeric(1000000000000LL)).evalf());
  std::ostringstream out;
  const cln::cl_I rounded = cln::round1(cln::the<cln::cl_R>(scaled.to_cl_N()));
  const bool negative = cln::minusp(rounded);
  std::ostringstream digits_out;
  digits_out << cln::abs(rounded);
  std::string text = digits_out.str();
  if (text.size() <= 12) text.insert(0, 13 - text.size(), '0');
  text.insert(text.size() - 12, ".");
  return (negative ? "-" : "") + text;
}

// The exact value of a symbol that is not a whole number of degrees.
std::string exact_text(const SymbolInfo& s, const Value& v) {
  std::ostringstream value;
  if (v.plain) {
    value << v.degrees;
  } else {
    value << 2 * s.divisor << "*atan(" << v.t << ")";
  }
  return value.str();
}

// Both sides at the point, with enough digits that the difference shows:
// 50 significant digits, more when the sides agree further than that.
std::optional<Counterexample> describe(const std::vector<SymbolInfo>& symbols,
                                       const std::vector<Value>& point, const ex& lhs,
                                       const ex& rhs, bool exact) {
  GiNaC::exmap substitution;
  Counterexample c;
  c.exact = exact;
  for (std::size_t i = 0; i < symbols.size(); ++i) {
    substitution[symbols[i].symbol] = value_in_radians(symbols[i], point[i]);
    AngleValue a;
    a.name = symbols[i].symbol.get_name();
    a.degrees = degrees_text(symbols[i], point[i], &a.exact_degrees);
    if (!a.exact_degrees) a.exact_value = exact_text(symbols[i], point[i]);
    c.angles.push_back(a);
  }
  for (long digits = working_digits; digits <= max_working_digits; digits *= 4) {
    const ScopedDigits scoped(digits);
    const auto left = evaluate(lhs, substitution);
    const auto right = evaluate(rhs, substitution);
    if (!left || !right) return std::nullopt;
    const numeric scale = std::max({numeric(1), GiNaC::abs(*left), GiNaC::abs(*right)});
    const numeric gap = GiNaC::abs(*left - *right) / scale;
    // Digits at which the sides part, with 10 guard digits of this precision.
    if (gap.is_zero() || gap < GiNaC::pow(numeric(10), -(digits - 10))) continue;
    const double parted = -std::log10(gap.to_double() > 0 ? gap.to_double() : 1e-300);
    const int shown = std::max(shown_digits, static_cast<int>(parted) + 5);
    if (shown > digits - 5) continue;
    c.left_value = format_significant(*left, shown);
    c.right_value = format_significant(*right, shown);
    return c;
  }
  return std::nullopt;
}

std::optional<std::vector<Value>> search(const AngleBasis& basis,
                                         const std::vector<SymbolInfo>& symbols,
                                         const PointConditions& conditions, Budget& budget) {
  // Phase 1: multiples of 15 degrees, exact in Q(sqrt 2, sqrt 3).
  std::vector<const std::vector<Value>*> nice;
  for (const auto& s : symbols) nice.push_back(&s.nice);
  for (std::size_t a = 0; a < combinations(nice); ++a) {
    const auto point = combination(nice, a);
    if (satisfies(basis, conditions, symbols, point, budget)) return point;
  }
  // Phase 2: rational points of the unit circle, where sin(12x) and such do
  // not vanish. A symbol that also appears bare would take a value that is
  // not a rational multiple of pi, which we cannot evaluate exactly.
  std::vector<const std::vector<Value>*> mixed;
  for (const auto& s : symbols) {
    if (s.angle && s.bare) return std::nullopt;
    mixed.push_back(s.angle ? &s.circle : &s.nice);
  }
  for (std::size_t a = 0; a < combinations(mixed); ++a) {
    const auto point = combination(mixed, a);
    if (satisfies(basis, conditions, symbols, point, budget)) return point;
  }
  // Phase 3: rational values of bare-only symbols (x^2 + 1 under a root).
  std::vector<const std::vector<Value>*> plain;
  bool any_plain = false;
  for (std::size_t i = 0; i < symbols.size(); ++i) {
    any_plain = any_plain || !symbols[i].plain.empty();
    plain.push_back(symbols[i].plain.empty() ? mixed[i] : &symbols[i].plain);
  }
  if (!any_plain) return std::nullopt;
  for (std::size_t a = 0; a < combinations(plain); ++a) {
    const auto point = combination(plain, a);
    if (satisfies(basis, conditions, symbols, point, budget)) return point;
  }
  return std::nullopt;
}

}  // namespace

std::string format_significant(const numeric& x, int digits) {
  if (x.is_zero()) return "0";
  const cln::cl_R value = cln::the<cln::cl_R>(x.to_cl_N());
  const cln::cl_R magnitude = cln::abs(value);
  const cln::float_format_t precision = cln::float_format(static_cast<uintE>(digits + 20));
  const cln::cl_F as_float = cln::cl_float(magnitude, precision);
  cln::cl_I exponent = cln::floor1(cln::ln(as_float) / cln::ln(cln::cl_float(10, precision)));
  cln::cl_I scaled;
  for (int tries = 0; tries < 3; ++tries) {
    const cln::cl_R shift = cln::expt(cln::cl_RA(10), digits - 1 - exponent);
    scaled = cln::round1(magnitude * shift);
    if (scaled >= cln::expt_pos(cln::cl_I(10), static_cast<uintL>(digits))) {
      exponent = exponent + 1;
    } else if (scaled < cln::expt_pos(cln::cl_I(10), static_cast<uintL>(digits - 1))) {
      exponent = exponent - 1;
    } else {
      break;
    }
  }
  std::ostringstream s;
  s << scaled;
  std::string mantissa = s.str();
  const long e = cln::cl_I_to_long(exponent);
  std::string text;
  if (e >= 0 && e < digits && e <= 20) {
    text = mantissa.substr(0, static_cast<std::size_t>(e) + 1);
    if (static_cast<std::size_t>(e) + 1 < mantissa.size())
      text += "." + mantissa.substr(static_cast<std::size_t>(e) + 1);
  } else if (e < 0 && e >= -5) {
    text = "0." + std::string(static_cast<std::size_t>(-e - 1), '0') + mantissa;
  } else {
    text = mantissa.substr(0, 1) + "." + mantissa.substr(1) + "e" + std::to_string(e);
  }
  return (cln::minusp(value) ? "-" : "") + text;
}

std::optional<Counterexample> find_exact_counterexample(const AngleBasis& basis,
                                                        const PointConditions& conditions,
                                                        const ex& lhs, const ex& rhs,
                                                        const DegreeDomain& domain,
                                                        Budget& budget) {
  const std::vector<SymbolInfo> symbols = symbols_of(basis, domain, conditions.inside_domain);
  const auto point = search(basis, symbols, conditions, budget);
  if (!point) return std::nullopt;
  return describe(symbols, *point, lhs, rhs, true);
}

std::optional<std::vector<AngleValue>> find_defined_point(const AngleBasis& basis,
                                                          const PointConditions& conditions,
                                                          const DegreeDomain& domain,
                                                          Budget& budget) {
  const std::vector<SymbolInfo> symbols = symbols_of(basis, domain, conditions.inside_domain);
  const auto point = search(basis, symbols, conditions, budget);
  if (!point) return std::nullopt;
  std::vector<AngleValue> angles;
  for (std::size_t i = 0; i < symbols.size(); ++i) {
    AngleValue a;
    a.name = symbols[i].symbol.get_name();
    a.degrees = degrees_text(symbols[i], (*point)[i], &a.exact_degrees);
    if (!a.exact_degrees) a.exact_value = exact_text(symbols[i], (*point)[i]);
    angles.push_back(a);
  }
  return angles;
}

std::optional<Counterexample> find_numeric_counterexample(const ex& lhs, const ex& rhs,
                                                          const DegreeDomain& domain,
                                                          const std::vector<ex>& divisors,
                                                          const std::vector<ex>& radicands,
                                                          Budget& budget) {
  std::set<std::string> seen;
  std::vector<SymbolInfo> symbols;
  for (const ex& side : {lhs, rhs}) {
    for (auto it = side.preorder_begin(); it != side.preorder_end(); ++it) {
      if (GiNaC::is_a<GiNaC::symbol>(*it)) {
        const auto& s = GiNaC::ex_to<GiNaC::symbol>(*it);
        if (seen.insert(s.get_name()).second) symbols.push_back(SymbolInfo{s});
      }
    }
  }
  std::sort(symbols.begin(), symbols.end(), [](const SymbolInfo& a, const SymbolInfo& b) {
    return a.symbol.get_name() < b.symbol.get_name();
  });
  for (auto& s : symbols) {
    auto d = domain.find(s.symbol.get_name());
    if (d != domain.end()) s.nice = domain_multiples(1, d->second);
    for (long k : free_multiples) s.nice.push_back({false, cln::cl_RA(15 * k), 0});
    for (const auto& [p, q] : circle_points) s.circle.push_back({true, 0, cln::cl_RA(p) / q});
  }
  const ScopedDigits digits(working_digits);
  for (const bool use_circle : {true, false}) {
    std::vector<const std::vector<Value>*> lists;
    for (const auto& s : symbols) lists.push_back(use_circle ? &s.circle : &s.nice);
    for (std::size_t a = 0; a < std::min<std::size_t>(combinations(lists), 8); ++a) {
      const auto point = combination(lists, a);
      budget.charge(divisors.size() + radicands.size() + 2, "the counterexample search");
      GiNaC::exmap substitution;
      for (std::size_t i = 0; i < symbols.size(); ++i)
        substitution[symbols[i].symbol] = value_in_radians(symbols[i], point[i]);
      // Only where every written divisor is clearly nonzero and every
      // radicand clearly positive: the sides are defined there.
      const numeric clear = GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), -40));
      const auto defined = [&] {
        for (const ex& d : divisors) {
          const auto v = evaluate(d, substitution);
          if (!v || GiNaC::abs(*v) < clear) return false;
        }
        for (const ex& r : radicands) {
          const auto v = evaluate(r, substitution);
          if (!v || *v < clear) return false;
        }
        return true;
      };
      if (!defined()) continue;
      if (auto c = describe(symbols, point, lhs, rhs, false)) return c;
    }
  }
  return std::nullopt;
}

}  // namespace dc::trig::detail

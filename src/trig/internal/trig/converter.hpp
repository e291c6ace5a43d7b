#pragma once
#ifndef DC_TRIG_INTERNAL
#error "a trig-internal header: only src/trig includes it (src/trig/CMakeLists.txt)"
#endif
// Internal to the trig layer: the conversion of a GiNaC expression into a
// quotient of reduced trig polynomials. Layers above use normal_form.hpp and
// decide.hpp instead.

#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <ginac/ginac.h>

#include "trig/angles.hpp"
#include "trig/budget.hpp"
#include "trig/structural_hash.hpp"
#include "trig/trig_poly.hpp"

namespace dc::trig::detail {

struct Fraction {
  TrigPoly numerator;
  TrigPoly denominator;
};

class Converter {
 public:
  /// `basis` must have scanned every expression later converted.
  Converter(const AngleBasis& basis, Budget& budget) : basis_(basis), budget_(budget) {}

  /// The expression as numerator/denominator, each reduced. Throws
  /// OutsideFragment or BudgetExceeded. Equal subexpressions are converted
  /// once. The work charged depends only on the expression, not on the
  /// order GiNaC keeps operands in (which changes from run to run), so a
  /// budget is exceeded or not the same way on every run.
  [[nodiscard]] Fraction convert(const GiNaC::ex& e);

  /// Divisors met so far (tan's cosine, bases of negative powers).
  [[nodiscard]] const std::vector<GiNaC::ex>& side_conditions() const { return side_conditions_; }

 private:
  Fraction convert_node(const GiNaC::ex& e);
  Fraction convert_power(const GiNaC::ex& base, const GiNaC::ex& exponent);
  Fraction convert_trig(const GiNaC::ex& e);
  ComplexTrigPoly exp_i(const LinearAngle& angle, const GiNaC::ex& shown);
  Fraction constant(const Surd& value) const;
  Fraction add(const Fraction& a, const Fraction& b);
  Fraction multiply(const Fraction& a, const Fraction& b);
  [[nodiscard]] std::optional<bool> negative_sign(const Fraction& f) const;
  Fraction normalize(Fraction f) const;
  void note_divisor(const GiNaC::ex& divisor);

  const AngleBasis& basis_;
  Budget& budget_;
  StructuralHasher hasher_;
  /// Keyed by structural hash, each entry compared with is_equal: whether a
  /// subexpression is met again must not depend on GiNaC sharing its node.
  std::unordered_map<std::uint64_t, std::vector<std::pair<GiNaC::ex, Fraction>>> memo_;
  /// e^{i angle} by angle, so sin(k x) and cos(k x) expand (c + i s)^k once.
  std::map<std::string, ComplexTrigPoly> exp_i_memo_;
  std::vector<GiNaC::ex> side_conditions_;
};

}  // namespace dc::trig::detail

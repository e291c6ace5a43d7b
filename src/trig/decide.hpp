#pragma once
// The identity decider: the only maker of IdentityVerdict.

#include <cstdint>
#include <map>
#include <string>
#include <utility>

#include <ginac/ginac.h>

#include "expr/syntax.hpp"
#include "trig/budget.hpp"
#include "trig/verdict.hpp"

namespace dc::trig {

struct DecideOptions {
  std::uint64_t work_units = Budget::default_units;
  /// When given, every decision also draws its work from this pool (the
  /// total for one derivation file). Not owned; must outlive the decider.
  WorkPool* pool = nullptr;
  /// Where to look first for a counterexample: symbol name -> open interval
  /// in degrees (e.g. 0 < phi < 90). Symbols not named range freely.
  std::map<std::string, std::pair<GiNaC::numeric, GiNaC::numeric>> domain_degrees;
  /// Points for the modular cross-check.
  int modular_points = 4;
};

class IdentityDecider {
 public:
  explicit IdentityDecider(DecideOptions options = {}) : options_(std::move(options)) {}

  /// Decides lhs = rhs for all real values of the symbols where both sides,
  /// as written, are defined: every divisor nonzero, every radicand >= 0.
  /// A side that divides by what is identically zero is UNPROVED (cause
  /// undefined), never PROVED; a REFUTED verdict always carries a point at
  /// which both sides are defined and differ. Runs the normal form and the
  /// independent modular check (which reads the written trees); throws
  /// InternalError when they disagree. Never throws for hard input: a
  /// budget or fragment problem is an UNPROVED verdict.
  [[nodiscard]] IdentityVerdict decide(const expr::Parsed& lhs, const expr::Parsed& rhs) const;
  /// decide() of expressions the kernel built itself, whose GiNaC form is
  /// what they are (no written divisor to keep).
  [[nodiscard]] IdentityVerdict decide(const GiNaC::ex& lhs, const GiNaC::ex& rhs) const;

 private:
  DecideOptions options_;
};

}  // namespace dc::trig

#pragma once
#ifndef DC_KERNEL_INTERNAL
#error "a kernel-internal header: only src/kernel includes it (src/kernel/CMakeLists.txt)"
#endif
// Range conditions of claims: a side or an angle "= e" is only right when e
// lies in [0, 180] degrees over the whole domain of the angles; checking the
// cosine alone would accept -e or 360 - e. Claims are linear in the angles,
// so over a box domain the extremes are at the corners: the check is exact.

#include <optional>
#include <string>
#include <vector>

#include <cln/rational.h>
#include <ginac/ginac.h>

#include "derivation/model.hpp"
#include "kernel/results.hpp"
#include "trig/verdict.hpp"

namespace dc::kernel::detail {

/// The open box lower_k < angle_k < upper_k, bounds in units of pi.
struct AngleBox {
  struct Bound {
    GiNaC::symbol symbol;
    cln::cl_RA lower;
    cln::cl_RA upper;
  };
  std::vector<Bound> bounds;
  /// Each angle's domain in degrees, for counterexample search.
  [[nodiscard]] std::map<std::string, std::pair<GiNaC::numeric, GiNaC::numeric>> degrees() const;
};

/// What angle_box throws: the declared domains are not a box.
struct BadDomain {
  DomainProblem problem;
};

/// Reads the declared domains. Throws BadDomain, naming the angle, when a
/// bound is not a constant multiple of pi or lower >= upper.
[[nodiscard]] AngleBox angle_box(const derivation::Derivation& d);

struct RangeCheck {
  trig::Verdict verdict = trig::Verdict::unproved;
  RangeFacts facts;
  std::optional<trig::Counterexample> witness;  ///< a point inside the domain where it fails
};

/// Is `value` in [0, pi] (strict: (0, pi)) at every point of the open box?
/// UNPROVED when `value` is not linear in the angles.
[[nodiscard]] RangeCheck check_range(const GiNaC::ex& value, const AngleBox& box, bool strict);

}  // namespace dc::kernel::detail

#pragma once

#include <stdexcept>

namespace dc::trig {

/// Thrown for an expression outside the fragment the kernel decides
/// (docs/architecture.md, "The kernel's mathematics"): sqrt of a non-constant, an angle that is not
/// rational-linear, a constant angle that is not a multiple of pi/12, a
/// symbolic exponent, a complex number. Callers make it UNPROVED with the
/// message as the reason.
class OutsideFragment : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dc::trig

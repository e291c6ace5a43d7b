#pragma once
// Exact angles in degrees, the one way the kernel's counterexamples and the
// report's range wording write a multiple of pi.

#include <string>

#include <cln/rational.h>

namespace dc::kernel {

/// "90" for 1/2 (a multiple of pi), "22.5", "180/7".
[[nodiscard]] std::string degrees_text(const cln::cl_RA& pi_multiple);

}  // namespace dc::kernel

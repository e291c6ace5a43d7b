#pragma once
#ifndef DC_KERNEL_INTERNAL
#error "a kernel-internal header: only src/kernel includes it (src/kernel/CMakeLists.txt)"
#endif
// Internal to the kernel: the kernel checks the shape of the model it is
// given before indexing into it. The loader guarantees this shape for every
// file it accepts, so a malformed model is a bug in derivcheck (exit 70),
// never an out-of-range read.

#include "derivation/model.hpp"

namespace dc::kernel::detail {

/// Throws trig::InternalError naming the first malformed part of `model`: a
/// target that is not an entry a11..a33 (p11.. for a product), a triangle
/// without three vertices, a claim with the wrong number of points or
/// without its value, an unknown point, product or factor.
void check_model_shape(const derivation::Derivation& model);

}  // namespace dc::kernel::detail

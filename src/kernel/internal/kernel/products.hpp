#pragma once
#ifndef DC_KERNEL_INTERNAL
#error "a kernel-internal header: only src/kernel includes it (src/kernel/CMakeLists.txt)"
#endif
// Internal to the kernel: the matrix-product method (the paper's second).

#include <memory>

#include "kernel/decide_claim.hpp"
#include "kernel/results.hpp"

namespace dc::kernel::detail {

[[nodiscard]] CheckedDerivation check_products(const Context& context,
                                               std::shared_ptr<const derivation::Derivation> model);

}  // namespace dc::kernel::detail

#pragma once
#ifndef DC_KERNEL_INTERNAL
#error "a kernel-internal header: only src/kernel includes it (src/kernel/CMakeLists.txt)"
#endif
// Internal to the kernel: the algebraic-substitution method (the paper's first).

#include <memory>

#include "kernel/decide_claim.hpp"
#include "kernel/results.hpp"

namespace dc::kernel::detail {

[[nodiscard]] CheckedDerivation check_substitution(
    const Context& context, std::shared_ptr<const derivation::Derivation> model);

}  // namespace dc::kernel::detail

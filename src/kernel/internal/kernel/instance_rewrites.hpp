#pragma once
#ifndef DC_KERNEL_INTERNAL
#error "a kernel-internal header: only src/kernel includes it (src/kernel/CMakeLists.txt)"
#endif
// Internal to the kernel: the middle line of a step's equation chain (the
// instance with each shifted sine and cosine replaced by its exact value),
// checked here so that renderers print only equations the kernel proved.

#include <optional>
#include <vector>

#include <ginac/ginac.h>

#include "kernel/decide_claim.hpp"
#include "kernel/results.hpp"

namespace dc::kernel::detail {

struct InstanceRewrites {
  std::vector<Rewrite> rewrites;
  std::optional<GiNaC::ex> rewritten;  ///< set only when every line is proved
};

/// The rewrites of `instance` in a deterministic order (by printed form),
/// each proved `from = to`, and the rewritten instance proved equal to it.
/// Empty when nothing is shifted or any of them is not proved.
[[nodiscard]] InstanceRewrites rewrite_instance(const Context& context, const GiNaC::ex& instance);

}  // namespace dc::kernel::detail

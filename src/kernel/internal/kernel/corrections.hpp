#pragma once
#ifndef DC_KERNEL_INTERNAL
#error "a kernel-internal header: only src/kernel includes it (src/kernel/CMakeLists.txt)"
#endif
// Internal to the kernel: the slips a student makes with an angle, as
// candidate corrections. Each is only a candidate: the kernel offers one as a
// suggestion after proving it right against the construction.

#include <vector>

#include <ginac/ginac.h>

namespace dc::kernel::detail {

/// Values near `value` a slip would turn into it, most likely first: the
/// sign of the varying part (90° - x for 90° + x), the supplement and
/// complement (180° - e, 90° - e), a dropped or added quarter turn, a sign
/// of the whole, and each angle symbol swapped for another of `angles`.
/// Excludes `value` itself; deterministic order.
[[nodiscard]] std::vector<GiNaC::ex> value_slips(const GiNaC::ex& value,
                                                 const std::vector<GiNaC::symbol>& angles);

/// `sum` with the sign of one of its terms flipped, for each term, then
/// `-sum`: the slips of a simplification.
[[nodiscard]] std::vector<GiNaC::ex> sign_slips(const GiNaC::ex& sum);

}  // namespace dc::kernel::detail

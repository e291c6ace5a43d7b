#pragma once
#ifndef DC_KERNEL_INTERNAL
#error "a kernel-internal header: only src/kernel includes it (src/kernel/CMakeLists.txt)"
#endif
// Internal to the kernel: the matrix a derivation's a_ij are compared with,
// computed independently by the methods layer from the declared convention.

#include <optional>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "kernel/decide_claim.hpp"
#include "kernel/results.hpp"
#include "methods/rotation.hpp"

namespace dc::kernel::detail {

struct ReferenceMatrix {
  std::optional<methods::Matrix3> matrix;
  std::optional<Convention> convention;  ///< as declared; none without a reference
  /// Why there is none: the reference_missing finding (without a
  /// convention when the derivation declares none).
  Finding missing;
};

/// Computes the reference matrix; on failure adds an UNPROVED setup claim.
[[nodiscard]] ReferenceMatrix reference_matrix(const Context& context,
                                               std::vector<ClaimResult>& setup);

/// "value is a_ij of the reference matrix", decided.
[[nodiscard]] ClaimResult reference_claim(const Context& context, const ReferenceMatrix& reference,
                                          const std::string& target, std::size_t row,
                                          std::size_t column, const GiNaC::ex& value,
                                          derivation::SourcePosition position);

}  // namespace dc::kernel::detail

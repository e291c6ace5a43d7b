#pragma once
// The text of a starting derivation file for `derivcheck new`: the
// construction (or matrices, or plane rotations) of a rotation sequence, its
// axes, the angles' domains and one commented step, written so that
// `derivcheck verify` proves it as it stands.

#include <string>
#include <vector>

#include "methods/rotation.hpp"

namespace dc::cli {

enum class SkeletonMethod { spherical, matrix_product, substitution };

struct SkeletonRequest {
  SkeletonMethod method = SkeletonMethod::spherical;
  std::vector<methods::Axis> axes;  ///< three, consecutive ones distinct (checked by the caller)
  std::vector<std::string> angles;  ///< three distinct names in the expression syntax
};

/// The coordinate names a substitution skeleton uses (xs, x1, x, ...), which
/// no angle may take.
[[nodiscard]] std::vector<std::string> substitution_coordinate_names(
    const std::vector<methods::Axis>& axes);

/// The derivation file. Throws std::invalid_argument when `request` breaks
/// the preconditions above.
[[nodiscard]] std::string derivation_skeleton(const SkeletonRequest& request);

}  // namespace dc::cli

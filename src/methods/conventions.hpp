#pragma once
// The twenty-four conventions of three rotations: the twelve sequences with
// consecutive axes distinct, each intrinsic or extrinsic.

#include <array>
#include <string_view>
#include <vector>

#include "methods/rotation.hpp"

namespace dc::methods {

/// The six Tait-Bryan sequences (three different axes), then the six proper
/// Euler sequences (first axis = last): xyz xzy yxz yzx zxy zyx xyx xzx yxy
/// yzy zxz zyz.
[[nodiscard]] const std::array<std::string_view, 12>& three_axis_sequences();

enum class SequenceKind {
  tait_bryan,    ///< three different axes, e.g. xyz (the paper's)
  proper_euler,  ///< first and last axis the same, e.g. zxz
  other,         ///< not three rotations, or two consecutive rotations about one axis
};

[[nodiscard]] SequenceKind sequence_kind(const std::vector<Axis>& axes);

}  // namespace dc::methods

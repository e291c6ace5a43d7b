#include "methods/conventions.hpp"

namespace dc::methods {

const std::array<std::string_view, 12>& three_axis_sequences() {
  static constexpr std::array<std::string_view, 12> sequences{
      "xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};
  return sequences;
}

SequenceKind sequence_kind(const std::vector<Axis>& axes) {
  if (axes.size() != 3 || axes[0] == axes[1] || axes[1] == axes[2]) return SequenceKind::other;
  return axes[0] == axes[2] ? SequenceKind::proper_euler : SequenceKind::tait_bryan;
}

}  // namespace dc::methods

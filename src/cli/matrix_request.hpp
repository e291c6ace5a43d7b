#pragma once
// The command line of `derivcheck matrix`, as given and as checked: the
// sequence read, the angle names in the expression syntax, and every
// combination of options that cannot work refused with a usage message.

#include <cstdint>
#include <string>
#include <vector>

#include "cli/limit_options.hpp"
#include "methods/rotation.hpp"
#include "report/matrix_header.hpp"

namespace dc::cli {

struct MatrixSettings {
  std::string sequence;
  bool intrinsic = false;  ///< the default; the flag only makes it explicit
  bool extrinsic = false;
  std::string angles;  ///< comma-separated; empty means the defaults
  bool active = false;
  std::string format = "text";
  std::string prove;  ///< "" or "orthogonal"
  std::string method = "normal-form";
  std::string derivative;  ///< the angle to differentiate by, or ""
  bool small_angle = false;
  bool inverse = false;
  std::uint64_t seed = 1963;
  int points = 4;
  LimitOptions limits;
};

/// A command line that can run.
struct MatrixRequest {
  std::vector<methods::Axis> axes;
  report::MatrixSubject subject;
  std::string derivative;  ///< the angle's name in the expression syntax, or ""
};

/// Throws std::invalid_argument, with the usage message, for a command line
/// that cannot run (exit 2).
[[nodiscard]] MatrixRequest checked_request(const MatrixSettings& settings);

}  // namespace dc::cli

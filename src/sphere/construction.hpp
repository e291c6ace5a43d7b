#pragma once
// The construction of a spherical derivation: named points on the unit
// sphere, each an original axis or an earlier point turned about another.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "sphere/vector.hpp"
#include "trig/budget.hpp"

namespace dc::sphere {

/// A construction the points of a loaded file cannot make: a name used
/// twice, an unknown point, an axis that is not a unit vector. The kernel
/// makes it an UNPROVED setup claim; any other exception is a bug.
class BadConstruction : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class Construction {
 public:
  /// Adds an original axis ('x', 'y', 'z'). Throws BadConstruction for
  /// a name already used or a bad axis letter.
  void add_axis(const std::string& name, char axis);
  /// Adds `of` turned counter-clockwise about `about` by `angle`. Throws
  /// BadConstruction for unknown or reused names, or for an axis that
  /// is not a unit vector; trig::BudgetExceeded / OutsideFragment from the
  /// arithmetic.
  void add_rotated(const std::string& name, const std::string& of, const std::string& about,
                   const GiNaC::ex& angle, trig::Budget& budget);

  [[nodiscard]] bool has(const std::string& name) const { return points_.count(name) != 0; }
  /// Throws std::out_of_range for an unknown name.
  [[nodiscard]] const Vector& point(const std::string& name) const;
  [[nodiscard]] const std::vector<std::string>& names() const { return order_; }

 private:
  std::map<std::string, Vector> points_;
  std::vector<std::string> order_;
};

}  // namespace dc::sphere

#include "sphere/construction.hpp"

#include <stdexcept>

namespace dc::sphere {

void Construction::add_axis(const std::string& name, char axis) {
  if (has(name)) throw BadConstruction("point '" + name + "' is defined twice");
  points_.emplace(name, unit_axis(axis));
  order_.push_back(name);
}

void Construction::add_rotated(const std::string& name, const std::string& of,
                               const std::string& about, const GiNaC::ex& angle,
                               trig::Budget& budget) {
  if (has(name)) throw BadConstruction("point '" + name + "' is defined twice");
  if (!has(of)) throw BadConstruction("unknown point '" + of + "'");
  if (!has(about)) throw BadConstruction("unknown point '" + about + "'");
  const Vector& k = point(about);
  // Every point is built as a unit vector; say so exactly rather than assume.
  if (!dot(k, k, budget).is_equal(GiNaC::ex(1))) {
    throw BadConstruction("axis '" + about + "' is not a unit vector");
  }
  points_.emplace(name, rotate(point(of), k, angle, budget));
  order_.push_back(name);
}

const Vector& Construction::point(const std::string& name) const {
  auto it = points_.find(name);
  if (it == points_.end()) throw std::out_of_range("unknown point '" + name + "'");
  return it->second;
}

}  // namespace dc::sphere

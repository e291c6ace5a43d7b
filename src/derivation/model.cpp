#include "derivation/model.hpp"

namespace dc::derivation {

const char* to_string(Method method) {
  switch (method) {
    case Method::spherical:
      return "spherical";
    case Method::substitution:
      return "substitution";
    case Method::matrix_product:
      return "matrix-product";
  }
  return "unknown";
}

const char* to_string(Quantity::Function function) {
  switch (function) {
    case Quantity::Function::cos:
      return "cos";
    case Quantity::Function::sin:
      return "sin";
    case Quantity::Function::tan:
      return "tan";
  }
  return "cos";
}

}  // namespace dc::derivation

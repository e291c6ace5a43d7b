#include "methods/derivative.hpp"

#include <string>
#include <utility>
#include <vector>

#include "trig/normal_form.hpp"

namespace dc::methods {

Matrix3 derivative(const Matrix3& r, const GiNaC::symbol& angle, trig::Budget& budget) {
  Matrix3 d;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) d[i][j] = trig::simplify(r[i][j].diff(angle), budget);
  }
  return d;
}

MatrixClaims prove_derivative_skew(const Matrix3& r, const Matrix3& dr,
                                   const trig::DecideOptions& options) {
  IdentityGroup skew{"dR*R^T + R*dR^T = 0", {}};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      GiNaC::ex sum = 0;
      for (std::size_t k = 0; k < 3; ++k) sum += dr[i][k] * r[j][k] + r[i][k] * dr[j][k];
      skew.identities.push_back(MatrixIdentity{
          "(dR*R^T + R*dR^T)_" + std::to_string(i + 1) + std::to_string(j + 1) + " = 0", sum, 0});
    }
  }
  return decide_claims({std::move(skew)}, options);
}

}  // namespace dc::methods

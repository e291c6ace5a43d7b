#include "methods/orthogonality.hpp"

#include <string>
#include <utility>
#include <vector>

namespace dc::methods {

OrthogonalityProof prove_orthogonal(const Matrix3& r, const trig::DecideOptions& options) {
  IdentityGroup gram{"R*R^T = I", {}};
  // All nine entries, although R*R^T is symmetric: the claim printed is the
  // whole matrix identity, and each entry is checked as stated.
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      gram.identities.push_back(MatrixIdentity{
          "(R*R^T)_" + std::to_string(i + 1) + std::to_string(j + 1) + " = " + (i == j ? "1" : "0"),
          r[i][0] * r[j][0] + r[i][1] * r[j][1] + r[i][2] * r[j][2], i == j ? 1 : 0});
    }
  }
  IdentityGroup det{"det(R) = 1", {MatrixIdentity{"det(R) = 1", determinant(r), 1}}};
  return decide_claims({std::move(gram), std::move(det)}, options);
}

}  // namespace dc::methods

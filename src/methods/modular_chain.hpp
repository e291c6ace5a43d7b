#pragma once
// The modular orthogonality test of `derivcheck matrix --method modular`:
// the chain of a rotation sequence with named angles, and the test of its
// passive or active matrix with the degree bound the probability rests on.
// Randomized, not a proof: nothing here makes an IdentityVerdict.

#include <string>
#include <vector>

#include "methods/modular_rotation.hpp"
#include "methods/rotation.hpp"

namespace dc::methods {

/// The chain of `axes` turning through `names` (one per axis): the same name
/// twice is the same angle and gets the same random value; distinct angles
/// are numbered in order of first appearance. Throws std::invalid_argument
/// when the sizes differ.
[[nodiscard]] AngleChain angle_chain(const std::vector<Axis>& axes,
                                     const std::vector<std::string>& names, Convention convention);

/// R*R^T = I and det(R) = 1 for the chain's passive matrix R, or for its
/// transpose when `active`, by check_orthogonal_modular. Each entry of a
/// chain of n rotations has degree <= n in the cos and sin of its angles:
/// the bound the false-pass probability is computed from.
[[nodiscard]] ModularOrthogonality check_chain_orthogonal_modular(const AngleChain& chain,
                                                                  bool active,
                                                                  const ModularOptions& options);

}  // namespace dc::methods

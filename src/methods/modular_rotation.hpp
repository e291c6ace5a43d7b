#pragma once
// R*R^T = I and det R = 1 for long rotation chains by exact evaluation in
// Z/pZ at random points of the unit circle (docs/architecture.md, "The kernel's mathematics"). No
// GiNaC expression is built: n rotations cost O(n) modular multiplications, so a chain of 10^5
// rotations takes about a second where the symbolic matrix would never fit in memory.
//
// This is a randomized identity test, not a proof: a nonzero value is an
// exact refutation, zero at every point makes the identity hold with high
// probability (Schwartz-Zippel). Nothing here makes an IdentityVerdict.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <cln/modinteger.h>

#include "methods/rotation.hpp"
#include "trig/modular_field.hpp"

namespace dc::methods {

using ModularMatrix = std::array<std::array<cln::cl_MI, 3>, 3>;

/// A rotation sequence as the modular test sees it: the axes, and for each
/// rotation which of the distinct angles it turns through (the same name
/// twice in --angles is the same angle, so it gets the same random value).
struct AngleChain {
  std::vector<Axis> axes;
  std::vector<std::size_t> angle_of;  ///< one per axis, each < angle_count
  std::size_t angle_count = 0;
  Convention convention = Convention::intrinsic;
};

/// The passive matrix of `chain` (same product as rotation_matrix) mod p,
/// with (cos, sin) of angle k given by points[k]. Throws
/// std::invalid_argument when the chain is inconsistent or points has not
/// angle_count entries.
[[nodiscard]] ModularMatrix evaluate_modular(const AngleChain& chain,
                                             const trig::modular::Field& field,
                                             std::span<const trig::modular::UnitPoint> points);

struct ModularOptions {
  std::uint64_t seed = 1963;  ///< picks the prime and the points; same seed, same output
  int points = 4;             ///< random points per claim, >= 1
  std::size_t prime_bits = 127;
};

enum class ModularOutcome {
  holds_at_all_points,  ///< zero at every point: holds with high probability
  refuted,              ///< nonzero at a point: exactly false
};

struct ModularClaim {
  std::string statement;  ///< "R*R^T = I" or "det(R) = 1"
  ModularOutcome outcome = ModularOutcome::refuted;
  int points_tested = 0;
  /// Total degree in the t = tan(u/2) of the claim's difference after
  /// clearing the (1 + t^2) denominators: the d of Schwartz-Zippel.
  std::uint64_t degree_bound = 0;
  /// For holds_at_all_points: a false identity passes with probability
  /// below 2^-probability_exponent. It is k*(bits - 1 - log2 d) for k
  /// points, capped at 100 to cover the small chance that the random prime
  /// divides every coefficient of a nonzero difference.
  unsigned probability_exponent = 0;
  std::string detail;  ///< for refuted: which entry was nonzero at which point
};

struct ModularOrthogonality {
  std::vector<ModularClaim> claims;  ///< "R*R^T = I", then "det(R) = 1"
  std::size_t prime_bits = 0;
  int points = 0;
  [[nodiscard]] bool all_hold() const;
};

/// A 3x3 matrix of trig polynomials in `angle_count` angles, given by its
/// value mod p at one unit point per angle.
struct ModularMatrixFunction {
  std::size_t angle_count = 0;
  /// Bound on each entry's total degree in the cos and sin of the angles
  /// (a chain of n rotations has degree <= n).
  std::uint64_t entry_degree = 0;
  std::function<ModularMatrix(const trig::modular::Field&,
                              std::span<const trig::modular::UnitPoint>)>
      evaluate;
};

/// Tests M*M^T = I and det(M) = 1 at options.points random points modulo a
/// random prime of options.prime_bits bits. Deterministic in options.seed.
/// Throws std::invalid_argument for points < 1 or a missing evaluate, and
/// std::runtime_error if no prime can be found (practically impossible).
[[nodiscard]] ModularOrthogonality check_orthogonal_modular(const ModularMatrixFunction& matrix,
                                                            const ModularOptions& options);

/// The same for the passive matrix of `chain`.
[[nodiscard]] ModularOrthogonality check_orthogonal_modular(const AngleChain& chain,
                                                            const ModularOptions& options);

}  // namespace dc::methods

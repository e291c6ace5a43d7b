#pragma once
// The angles back from a rotation matrix: formulas in asin, acos and atan2 of
// its entries a_ij, read off the matrix's structure. A Tait-Bryan sequence
// (xyz) has one entry +-sin of the middle angle, and its row and column hold
// +-cos(middle) times sin and cos of the other two angles; a proper Euler
// sequence (zxz) has cos of the middle angle, and +-sin(middle) times sin and
// cos of the others. Each entry the formulas read is proved by the kernel to
// have that form. asin, acos and atan2 are outside the kernel's fragment and
// the expression syntax: the formulas are text and numbers here, never
// expressions given to the parser or the decider.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "methods/conventions.hpp"
#include "methods/matrix_claims.hpp"
#include "methods/rotation.hpp"
#include "trig/decide.hpp"

namespace dc::methods {

/// sign * a_(row+1)(column+1).
struct EntryRef {
  int sign = 1;
  std::size_t row = 0;  ///< 0-based
  std::size_t column = 0;
};

enum class InverseFunction { asin, acos, atan2 };

/// One angle as a function of the entries.
struct AngleRecovery {
  std::size_t rotation = 0;  ///< which rotation of the sequence (0, 1, 2)
  InverseFunction function = InverseFunction::atan2;
  EntryRef first;                  ///< the argument of asin/acos, or atan2's y
  std::optional<EntryRef> second;  ///< atan2's x
};

/// Gimbal lock: the middle angle at one end of its range, where only a sum
/// or difference of the other two is determined.
struct GimbalCase {
  GiNaC::ex middle_value;  ///< pi/2, -pi/2 (Tait-Bryan); 0, pi (proper Euler)
  int sign_of_last = 1;    ///< first angle + sign_of_last * last angle is determined
  EntryRef y;              ///< that combination is atan2(y, x)
  EntryRef x;
  /// a_y and a_x are the sine and cosine of the combination there.
  MatrixClaims entries;
  /// R at that middle angle is unchanged when the first angle grows by t and
  /// the last changes by -sign_of_last * t: nine entries, decided.
  MatrixClaims invariance;
};

struct InverseFormulas {
  SequenceKind kind = SequenceKind::other;
  std::array<std::string, 3> names;  ///< the angle of each rotation
  /// The middle angle first, then the one read from its row, then the one
  /// from its column.
  std::array<AngleRecovery, 3> recovery;
  /// The five entries the formulas read, each proved to have its form.
  MatrixClaims structure;
  std::vector<GimbalCase> gimbal;  ///< the two ends of the middle angle's range
  /// trig::combine of the structure's, the entries' and the invariances' verdicts.
  [[nodiscard]] trig::Verdict verdict() const;
  [[nodiscard]] bool all_proved() const { return verdict() == trig::Verdict::proved; }
};

/// Derives the formulas for `r`, the (passive or transposed) matrix of a
/// sequence of three rotations of kind `kind` through `angles` (one per
/// rotation, distinct), as rotation_matrix gives it. Throws
/// std::invalid_argument for SequenceKind::other or repeated angles, and
/// std::logic_error if the structure is not found (a bug: every one of the
/// 24 conventions has it).
[[nodiscard]] InverseFormulas derive_inverse(const Matrix3& r,
                                             const std::array<GiNaC::symbol, 3>& angles,
                                             SequenceKind kind, const trig::DecideOptions& options);

/// "a31", "-a32".
[[nodiscard]] std::string entry_text(const EntryRef& e);
/// "asin(a31)", "atan2(-a32, a33)".
[[nodiscard]] std::string formula_text(const AngleRecovery& r);
/// "phi = 90deg" for a gimbal case.
[[nodiscard]] std::string gimbal_condition(const InverseFormulas& f, const GimbalCase& g);
/// "omega + kappa" for a gimbal case.
[[nodiscard]] std::string gimbal_combination(const InverseFormulas& f, const GimbalCase& g);
/// The range of each angle the formulas return, e.g. "-90deg < phi < 90deg".
[[nodiscard]] std::string middle_domain(const InverseFormulas& f);

using NumericMatrix = std::array<std::array<double, 3>, 3>;

/// The angles (radians, one per rotation, in rotation order) by the formulas,
/// with std::asin, std::acos and std::atan2; asin and acos arguments are
/// clamped to [-1, 1] against rounding.
[[nodiscard]] std::array<double, 3> recover_angles(const InverseFormulas& f,
                                                   const NumericMatrix& m);
/// The gimbal case's combination (radians) by atan2.
[[nodiscard]] double recover_combination(const GimbalCase& g, const NumericMatrix& m);

}  // namespace dc::methods

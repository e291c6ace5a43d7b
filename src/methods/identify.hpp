#pragma once
// Which rotation convention is a given 3x3 table? Every candidate (24
// conventions, passive or transposed, every assignment of the three given
// angles to the three rotations, each angle possibly negated) is compared
// with the table entry by entry; a candidate is a match only when the
// kernel's IdentityDecider PROVES all nine entries equal.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "methods/rotation.hpp"
#include "trig/budget.hpp"
#include "trig/decide.hpp"
#include "trig/verdict.hpp"

namespace dc::methods {

/// One way of reading a table as a rotation matrix.
struct ConventionCandidate {
  std::string sequence;  ///< one of three_axis_sequences()
  Convention convention = Convention::intrinsic;
  /// The table is the transpose of the passive matrix (the active matrix,
  /// `derivcheck matrix --active`).
  bool transposed = false;
  /// angle_of[k]: the index, among the given angles, of the angle the k-th
  /// rotation of the sequence turns through.
  std::array<std::size_t, 3> angle_of{0, 1, 2};
  /// negated[k]: the k-th rotation turns through minus that angle.
  std::array<bool, 3> negated{false, false, false};

  [[nodiscard]] std::size_t negations() const;
};

/// One entry of the table against the candidate's entry, decided.
struct EntryCheck {
  std::size_t row = 0;  ///< 0-based
  std::size_t column = 0;
  GiNaC::ex given;     ///< the table's entry, as parsed
  GiNaC::ex expected;  ///< the candidate's entry, in the kernel's normal form
  trig::IdentityVerdict verdict;
};

/// A candidate with the decider's verdict on each of the nine entries.
struct CandidateCheck {
  ConventionCandidate candidate;
  std::vector<EntryCheck> entries;  ///< all nine, row by row
  [[nodiscard]] bool all_proved() const;
};

struct IdentifyOptions {
  trig::DecideOptions decide;
  /// Also try each angle negated (tables that write -omega for omega).
  bool negated_angles = true;
};

struct Identification {
  /// Every candidate whose nine entries are all PROVED equal, in the order
  /// of candidate_order(): fewest negated angles first, then passive before
  /// transposed, then three_axis_sequences() order, intrinsic first, then
  /// angle orders lexicographically.
  std::vector<CandidateCheck> matches;
  /// When nothing matches: the candidate with the most entries equal (the
  /// first in order among ties), all nine entries decided.
  std::optional<CandidateCheck> nearest;
  std::size_t nearest_equal_entries = 0;
  std::size_t candidates_tried = 0;
};

/// Every candidate, in the order the matches are reported.
[[nodiscard]] std::vector<ConventionCandidate> candidate_order(bool negated_angles);

/// The candidate's matrix in `angles`, in the kernel's normal form.
/// Throws std::invalid_argument for a sequence not of three rotations and
/// trig::BudgetExceeded when the work would exceed `budget`.
[[nodiscard]] Matrix3 candidate_matrix(const ConventionCandidate& candidate,
                                       const std::array<GiNaC::symbol, 3>& angles,
                                       trig::Budget& budget);

/// Compares `table` (entries over `angles`) with every candidate. An exact
/// pre-filter (normal forms compared, no numbers) discards candidates that
/// differ; each remaining candidate is decided entry by entry by
/// IdentityDecider(options.decide), and reported as a match only if all
/// nine are PROVED. Never throws for hard input (an entry outside the
/// kernel's fragment is never PROVED); throws trig::InternalError when the
/// normal form and the modular check disagree.
[[nodiscard]] Identification identify(const Matrix3& table,
                                      const std::array<GiNaC::symbol, 3>& angles,
                                      const IdentifyOptions& options);

}  // namespace dc::methods

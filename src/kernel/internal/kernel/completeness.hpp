#pragma once
#ifndef DC_KERNEL_INTERNAL
#error "a kernel-internal header: only src/kernel includes it (src/kernel/CMakeLists.txt)"
#endif
// Internal to the kernel: a derivation of the rotation matrix derives each
// entry a_ij exactly once, or exactly the subset it declares with
// `derives = [...]` (docs/derivation-format.md). A missing entry, a second
// derivation of one, or an entry outside the declared subset is a REFUTED
// structure claim: a proof that the formulas hold must fail when one is
// missing.

#include <array>
#include <optional>
#include <string>

#include "derivation/model.hpp"
#include "kernel/results.hpp"

namespace dc::kernel::detail {

class EntryLedger {
 public:
  explicit EntryLedger(const derivation::Derivation& model);

  /// Records that step `step` derives `target` (a11 ... a33, checked by the
  /// caller). A REFUTED structure claim, at the target, when an earlier step
  /// derived it too or the file's `derives` leaves it out; else none.
  [[nodiscard]] std::optional<ClaimResult> record(const derivation::Name& step,
                                                  const derivation::Name& target);
  /// Whether the last recorded entry was the first derivation of it.
  [[nodiscard]] bool last_was_first() const { return last_was_first_; }

  /// The setup claim that every entry to derive is derived: PROVED, or
  /// REFUTED naming the missing ones, at `derives` or else at `method`.
  [[nodiscard]] ClaimResult coverage() const;

 private:
  struct Entry {
    bool wanted = true;
    std::optional<derivation::Name> first;  ///< the step that derived it first
  };
  const derivation::Derivation& model_;
  std::array<std::array<Entry, 3>, 3> entries_;
  bool last_was_first_ = false;
};

}  // namespace dc::kernel::detail

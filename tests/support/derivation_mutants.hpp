#pragma once
// Helpers for the tests that mutate a derivation file's text: where an
// expression stands in the file, which steps fail, and every one-sign flip.

#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "derivation/model.hpp"
#include "kernel/results.hpp"

namespace dc::test {

/// The text of a file below the source tree.
std::string read_source(const std::string& relative);

/// Byte offset of a 1-based line and code-point column in `text`.
std::size_t offset_of(const std::string& text, derivation::SourcePosition p);

/// Ids of the steps of `d` that are not PROVED.
std::set<std::string> failing_steps(const kernel::CheckedDerivation& d);

/// One sign (+ to -, - to +) flipped in one expression of a spherical step.
struct SignFlip {
  std::string step;        ///< the id of the step holding the expression
  std::string expression;  ///< the expression as written
  std::size_t index = 0;   ///< the sign's offset inside it
  std::string mutant;      ///< the whole file's text with that sign flipped
};

/// Every sign of every claim value, instance and result of `model`, which
/// was loaded from `text`.
std::vector<SignFlip> sign_flips(const std::string& text, const derivation::Derivation& model);

}  // namespace dc::test

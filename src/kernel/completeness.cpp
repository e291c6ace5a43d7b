#include "kernel/completeness.hpp"

#include <vector>

#include "kernel/result_maker.hpp"

namespace dc::kernel::detail {
namespace {

std::string entry_name(std::size_t row, std::size_t column) {
  return "a" + std::to_string(row + 1) + std::to_string(column + 1);
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  }
  return out;
}

}  // namespace

EntryLedger::EntryLedger(const derivation::Derivation& model) : model_(model) {
  if (!model_.derives) return;
  for (auto& row : entries_)
    for (auto& entry : row) entry.wanted = false;
  for (const auto& name : *model_.derives) {
    entries_[static_cast<std::size_t>(name.text[1] - '1')]
            [static_cast<std::size_t>(name.text[2] - '1')]
                .wanted = true;
  }
}

std::optional<ClaimResult> EntryLedger::record(const derivation::Name& step,
                                               const derivation::Name& target) {
  Entry& entry = entries_[static_cast<std::size_t>(target.text[1] - '1')]
                         [static_cast<std::size_t>(target.text[2] - '1')];
  const std::string& name = target.text;
  last_was_first_ = !entry.first;
  if (entry.first) {
    return ResultMaker::claim(
        name + " is derived once", ClaimKind::structure, target.position, Verdict::refuted,
        name + " is derived twice: first by step '" + entry.first->text + "' (line " +
            std::to_string(entry.first->position.line) + "), again by step '" + step.text +
            "'; each entry is derived exactly once");
  }
  entry.first = step;
  if (!entry.wanted) {
    return ResultMaker::claim(name + " is one of the entries the file derives",
                              ClaimKind::structure, target.position, Verdict::refuted,
                              name + " is not in the file's `derives` (line " +
                                  std::to_string(model_.derives_position.line) +
                                  "); add it there or remove the step");
  }
  return std::nullopt;
}

ClaimResult EntryLedger::coverage() const {
  std::vector<std::string> missing;
  std::size_t wanted = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      if (!entries_[i][j].wanted) continue;
      ++wanted;
      if (!entries_[i][j].first) missing.push_back(entry_name(i, j));
    }
  }
  const bool subset = model_.derives.has_value();
  const derivation::SourcePosition where =
      subset ? model_.derives_position : model_.method_position;
  const std::string what = subset ? "the file derives each entry it declares in `derives`"
                                  : "the file derives each of the 9 entries of the matrix";
  if (missing.empty()) {
    return ResultMaker::claim(what, ClaimKind::structure, where, Verdict::proved,
                              subset ? "each of the " + std::to_string(wanted) +
                                           " declared entries is derived exactly once"
                                     : "each entry a11 to a33 is derived exactly once");
  }
  const std::string verb = missing.size() == 1 ? " is" : " are";
  const std::string count = std::to_string(wanted - missing.size()) + " of the " +
                            std::to_string(wanted) + (subset ? " declared" : "") + " entries";
  return ResultMaker::claim(what, ClaimKind::structure, where, Verdict::refuted,
                            joined(missing) + verb + " not derived (the file derives " + count +
                                (subset ? ")" : "; declare `derives = [...]` to derive a subset)"));
}

}  // namespace dc::kernel::detail

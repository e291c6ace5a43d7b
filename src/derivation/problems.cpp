#include "derivation/problems.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <utility>

#include "derivation/messages.hpp"

namespace dc::derivation::detail {

diag::Diagnostic error_at(const std::string& name, SourcePosition position,
                          const std::string& message) {
  return {name, position, diag::Severity::error, printable(message, SIZE_MAX), {}};
}

std::vector<diag::Diagnostic> Problems::diagnostics(const std::string& name,
                                                    std::size_t max_errors) const {
  std::vector<Problem> sorted = problems_;
  std::stable_sort(sorted.begin(), sorted.end(), [](const Problem& a, const Problem& b) {
    return std::pair(a.position.line, a.position.column) <
           std::pair(b.position.line, b.position.column);
  });
  const std::size_t reported = std::min(sorted.size(), std::max<std::size_t>(max_errors, 1));
  std::vector<diag::Diagnostic> diagnostics;
  for (std::size_t i = 0; i < reported; ++i) {
    diagnostics.push_back(error_at(name, sorted[i].position, sorted[i].message));
  }
  if (reported < sorted.size()) {
    diagnostics.push_back(error_at(
        name, sorted[reported].position,
        "too many errors: " + std::to_string(sorted.size() - reported) + " more not shown"));
  }
  return diagnostics;
}

}  // namespace dc::derivation::detail

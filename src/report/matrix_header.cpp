#include "report/matrix_header.hpp"

#include <cstddef>
#include <functional>
#include <set>

namespace dc::report {

std::string shown_sequence(const std::string& sequence) {
  constexpr std::size_t shown = 36;
  if (sequence.size() <= shown) return sequence;
  return sequence.substr(0, shown) + "... (" + std::to_string(sequence.size()) + " rotations)";
}

std::vector<std::string> distinct_names(const std::vector<std::string>& names) {
  std::vector<std::string> result;
  std::set<std::string, std::less<>> seen;
  for (const auto& n : names) {
    if (seen.insert(n).second) result.push_back(n);
  }
  return result;
}

std::string join_names(const std::vector<std::string>& items, const std::string& separator) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += (i == 0 ? "" : separator) + items[i];
  return s;
}

std::string describe_matrix(const MatrixSubject& subject) {
  std::string s = "rotation " + shown_sequence(subject.sequence) + ", ";
  s += subject.extrinsic ? "extrinsic (about the fixed axes), "
                         : "intrinsic (about the moving axes), ";
  s += subject.active ? "active (column j = new axis j in old coordinates: x* = R x)"
                      : "passive (row i = new axis i in old coordinates: x = R x*)";
  return s;
}

std::string describe_matrix_short(const MatrixSubject& subject) {
  return "sequence " + shown_sequence(subject.sequence) + ", " +
         (subject.extrinsic ? "extrinsic" : "intrinsic") + ", " +
         (subject.active ? "active: column j is new axis j in old coordinates (x* = R x)"
                         : "passive: row i is new axis i in old coordinates (x = R x*)");
}

nlohmann::ordered_json matrix_json_header(const MatrixSubject& subject) {
  nlohmann::ordered_json j;
  j["sequence"] = subject.sequence;
  j["convention"] = subject.extrinsic ? "extrinsic" : "intrinsic";
  j["passive"] = !subject.active;
  j["angles"] = subject.angles;
  return j;
}

MatrixEntries print_matrix_entries(const methods::Matrix3& m, const expr::SymbolTable& symbols,
                                   expr::Syntax syntax) {
  expr::PrintOptions options;
  options.syntax = syntax;
  MatrixEntries entries;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) entries[i][j] = expr::print(m[i][j], symbols, options);
  }
  return entries;
}

void write_text_entries(std::ostream& out, const MatrixEntries& e) {
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      out << 'a' << (i + 1) << (j + 1) << " = " << e[i][j] << '\n';
    }
  }
}

nlohmann::ordered_json matrix_json(const MatrixEntries& e) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& row : e) rows.push_back(nlohmann::ordered_json(row));
  return rows;
}

}  // namespace dc::report

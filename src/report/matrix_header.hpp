#pragma once
// What `derivcheck matrix` prints a matrix of (the sequence, the convention,
// passive or active, the angle names), as every output format heads it.

#include <array>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "expr/printer.hpp"
#include "expr/symbol_table.hpp"
#include "methods/rotation.hpp"

namespace dc::report {

struct MatrixSubject {
  std::string sequence;  ///< as given, e.g. "xyz"
  bool extrinsic = false;
  bool active = false;
  std::vector<std::string> angles;  ///< one per rotation (repeats allowed)
};

/// The sequence as headers and messages show it: long chains cut short.
[[nodiscard]] std::string shown_sequence(const std::string& sequence);

/// Distinct names in order of first appearance: the parameters of generated
/// code (the same name twice is the same angle).
[[nodiscard]] std::vector<std::string> distinct_names(const std::vector<std::string>& names);

[[nodiscard]] std::string join_names(const std::vector<std::string>& items,
                                     const std::string& separator);

/// "rotation xyz, intrinsic (about the moving axes), passive (...)".
[[nodiscard]] std::string describe_matrix(const MatrixSubject& subject);
/// The shorter form for comments of generated code.
[[nodiscard]] std::string describe_matrix_short(const MatrixSubject& subject);

/// {"sequence", "convention", "passive", "angles"}: the head of every JSON.
[[nodiscard]] nlohmann::ordered_json matrix_json_header(const MatrixSubject& subject);

/// The nine entries printed in one syntax, [row][column].
using MatrixEntries = std::array<std::array<std::string, 3>, 3>;

[[nodiscard]] MatrixEntries print_matrix_entries(const methods::Matrix3& m,
                                                 const expr::SymbolTable& symbols,
                                                 expr::Syntax syntax);

/// "a11 = ...", one line per entry, row by row.
void write_text_entries(std::ostream& out, const MatrixEntries& e);

/// The rows as a JSON array of three arrays of three strings.
[[nodiscard]] nlohmann::ordered_json matrix_json(const MatrixEntries& e);

}  // namespace dc::report

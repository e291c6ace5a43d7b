#pragma once
// The table `derivcheck identify` reads: a JSON file {"angles": [three
// names], "matrix": [[three expressions] x 3]}, as `derivcheck matrix SEQ
// --format json` writes it. Every problem is a positioned diag::Diagnostic
// (line and column in code points), thrown together as a LoadError.

#include <array>
#include <string>
#include <string_view>

#include <ginac/ginac.h>

#include "derivation/loader.hpp"
#include "expr/symbol_table.hpp"

namespace dc::derivation {

struct MatrixTable {
  expr::SymbolTable symbols{true};
  std::array<GiNaC::symbol, 3> angles;
  std::array<std::string, 3> names;  ///< in the expression syntax ("omega" for "ω")
  /// [row][column], as parsed (methods::Matrix3 is the same type).
  std::array<std::array<GiNaC::ex, 3>, 3> matrix;
};

/// Reads the table at `path`: a regular file only (opening a FIFO would
/// block) of at most limits.max_file_bytes; entries are parsed with
/// limits.expressions. Throws LoadError with every problem found.
[[nodiscard]] MatrixTable load_matrix_table(const std::string& path, const LoadLimits& limits);

/// The same for `text`, named `name` in diagnostics.
[[nodiscard]] MatrixTable read_matrix_table(std::string_view text, const std::string& name,
                                            const LoadLimits& limits);

/// The angle's name in the expression syntax: `name` itself, or the ASCII
/// name of a Greek letter ("ω" -> "omega"). Throws std::invalid_argument,
/// saying why, for anything the parser would not read back as that one
/// symbol (a reserved name, not an identifier).
[[nodiscard]] std::string expression_angle_name(const std::string& name);

}  // namespace dc::derivation

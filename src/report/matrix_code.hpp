#pragma once
// A matrix of `derivcheck matrix` as code: a LaTeX bmatrix, a C function or a
// Python function, with a comment saying what it computes.

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "expr/symbol_table.hpp"
#include "methods/rotation.hpp"
#include "report/matrix_header.hpp"

namespace dc::report {

/// What generated code computes: its comment and, for C and Python, the
/// function's name.
struct CodeTarget {
  std::string title;     ///< "Rotation matrix", "Derivative dR/domega of the rotation matrix"
  std::string function;  ///< "rotation_matrix", "rotation_matrix_d_omega"
};

/// The matrix R, its derivative by `derivative_angle` (when not empty), or
/// its first-order form (`small_angle`).
[[nodiscard]] CodeTarget code_target(const std::string& derivative_angle, bool small_angle);

/// "latex", "c" and "python" are code; "text" and "json" are not.
[[nodiscard]] bool is_code_format(const std::string& format);

/// Why one of `parameters` cannot be a parameter of the generated function
/// (a keyword or a name it uses), or nullopt.
[[nodiscard]] std::optional<std::string> parameter_name_problem(
    const std::vector<std::string>& parameters, const std::string& format,
    const std::string& function);

/// Writes `m` in `format` ("latex", "c" or "python").
void write_matrix_code(std::ostream& out, const MatrixSubject& subject, const std::string& format,
                       const CodeTarget& target, const methods::Matrix3& m,
                       const expr::SymbolTable& symbols);

}  // namespace dc::report

#pragma once
// The output of `derivcheck matrix` in text and JSON (and, through
// matrix_code.hpp, LaTeX, C and Python): the matrix R, its derivative, its
// first-order form, and the claims decided about each. Only prints what
// methods computed and decided.

#include <cstdint>
#include <ostream>
#include <string>

#include "expr/symbol_table.hpp"
#include "methods/matrix_claims.hpp"
#include "methods/modular_rotation.hpp"
#include "methods/rotation.hpp"
#include "report/matrix_header.hpp"

namespace dc::report {

/// What every writer needs: the subject, the format ("text", "json",
/// "latex", "c" or "python") and the symbols the entries are printed with.
struct MatrixOutput {
  const MatrixSubject& subject;
  const std::string& format;
  const expr::SymbolTable& symbols;
};

/// R, and the orthogonality claims when `proof` is not null (text or JSON
/// only; a code format prints R alone).
void write_matrix(std::ostream& out, const MatrixOutput& o, const methods::Matrix3& r,
                  const methods::MatrixClaims* proof);

/// --prove orthogonal when R itself could not be computed: UNPROVED with
/// `reason`, in text or JSON.
void write_matrix_not_computed(std::ostream& out, const MatrixSubject& subject,
                               const std::string& format, const std::string& reason);

/// dR/dangle and its check dR*R^T + R*dR^T = 0 (a code format only when the
/// check is PROVED: the caller refuses otherwise).
void write_derivative(std::ostream& out, const MatrixOutput& o, const std::string& angle,
                      const methods::Matrix3& d, const methods::MatrixClaims& check);

/// The first-order matrix R1 and its check, group by group.
void write_small_angle(std::ostream& out, const MatrixOutput& o, const methods::Matrix3& r1,
                       const methods::MatrixClaims& check);

/// The modular test of --method modular, in text or JSON.
void write_modular(std::ostream& out, const MatrixSubject& subject, const std::string& format,
                   const methods::ModularOrthogonality& result, std::uint64_t seed);

}  // namespace dc::report

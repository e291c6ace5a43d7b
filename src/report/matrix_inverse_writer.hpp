#pragma once
// `derivcheck matrix --inverse` in text and JSON: the formulas that recover
// the angles, their domain, the gimbal-lock cases and the structure they
// read, as methods::derive_inverse proved it.

#include <ostream>

#include "methods/inverse.hpp"
#include "report/matrix_writer.hpp"

namespace dc::report {

void write_inverse(std::ostream& out, const MatrixOutput& o, const methods::InverseFormulas& f);

}  // namespace dc::report

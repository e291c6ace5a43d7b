#pragma once
// What the benchmark programs share: the paper's derivation file, its nine
// rule instances, and rotation chains about the axes x, y, z, x, ...

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "derivation/model.hpp"
#include "expr/symbol_table.hpp"
#include "methods/rotation.hpp"

namespace dc::bench {

/// derivations/tewinkel-1963-spherical.toml in the source tree.
[[nodiscard]] std::string paper_file();

/// The paper's derivation, loaded once per process (benchmarks that time
/// loading call derivation::load_file themselves).
[[nodiscard]] const derivation::Derivation& paper();

/// "xyzxyz..." with n letters: consecutive rotations about different axes.
[[nodiscard]] std::string chain_sequence(std::size_t n);

/// The symbolic passive matrix of the intrinsic chain of n rotations through
/// t1, ..., tn, in normal form, as `derivcheck matrix` computes it.
[[nodiscard]] methods::Matrix3 chain_matrix(std::size_t n, expr::SymbolTable& symbols);

}  // namespace dc::bench

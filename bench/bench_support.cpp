#include "bench_support.hpp"

#include "derivation/loader.hpp"
#include "trig/budget.hpp"

namespace dc::bench {

std::string paper_file() {
  return std::string(DERIVCHECK_SOURCE_DIR) + "/derivations/tewinkel-1963-spherical.toml";
}

const derivation::Derivation& paper() {
  static const derivation::Derivation loaded = derivation::load_file(paper_file());
  return loaded;
}

std::string chain_sequence(std::size_t n) {
  std::string sequence;
  for (std::size_t k = 0; k < n; ++k) sequence += "xyz"[k % 3];
  return sequence;
}

methods::Matrix3 chain_matrix(std::size_t n, expr::SymbolTable& symbols) {
  std::vector<GiNaC::ex> angles;
  for (const std::string& name : methods::default_angle_names(n)) {
    angles.emplace_back(symbols.declare(name));
  }
  trig::Budget budget(std::uint64_t{1} << 40);  // as much as the chain needs
  return methods::rotation_matrix(methods::parse_sequence(chain_sequence(n)), angles,
                                  methods::Convention::intrinsic, budget);
}

}  // namespace dc::bench

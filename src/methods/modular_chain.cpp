#include "methods/modular_chain.hpp"

#include <cstddef>
#include <functional>
#include <map>
#include <span>
#include <stdexcept>
#include <utility>

namespace dc::methods {

AngleChain angle_chain(const std::vector<Axis>& axes, const std::vector<std::string>& names,
                       Convention convention) {
  if (axes.size() != names.size()) {
    throw std::invalid_argument("angle_chain: one angle name per rotation is needed");
  }
  AngleChain chain;
  chain.axes = axes;
  chain.convention = convention;
  std::map<std::string, std::size_t, std::less<>> index;
  chain.angle_of.reserve(names.size());
  for (const auto& n : names) {
    const auto [it, inserted] = index.try_emplace(n, index.size());
    chain.angle_of.push_back(it->second);
  }
  chain.angle_count = index.size();
  return chain;
}

ModularOrthogonality check_chain_orthogonal_modular(const AngleChain& chain, bool active,
                                                    const ModularOptions& options) {
  ModularMatrixFunction matrix;
  matrix.angle_count = chain.angle_count;
  matrix.entry_degree = chain.axes.size();
  matrix.evaluate = [&chain, active](const trig::modular::Field& field,
                                     std::span<const trig::modular::UnitPoint> points) {
    ModularMatrix m = evaluate_modular(chain, field, points);
    if (active) {
      for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = i + 1; j < 3; ++j) std::swap(m[i][j], m[j][i]);
      }
    }
    return m;
  };
  return check_orthogonal_modular(matrix, options);
}

}  // namespace dc::methods

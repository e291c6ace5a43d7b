// Rotation chains about x, y, z, x, ...: the symbolic matrix in normal form,
// and the exact proof of R*R^T = I and det R = 1 (ten decisions).

#include <benchmark/benchmark.h>

#include "bench_support.hpp"
#include "methods/orthogonality.hpp"

namespace dc::bench {
namespace {

void BM_ChainMatrix(benchmark::State& state) {
  for (auto _ : state) {
    expr::SymbolTable symbols;
    benchmark::DoNotOptimize(chain_matrix(static_cast<std::size_t>(state.range(0)), symbols));
  }
}
BENCHMARK(BM_ChainMatrix)->DenseRange(3, 12, 3)->Unit(benchmark::kMillisecond);

void BM_ChainOrthogonalityProof(benchmark::State& state) {
  expr::SymbolTable symbols;
  const methods::Matrix3 r = chain_matrix(static_cast<std::size_t>(state.range(0)), symbols);
  trig::DecideOptions options;
  options.work_units = std::uint64_t{1} << 40;
  for (auto _ : state) {
    const methods::OrthogonalityProof proof = methods::prove_orthogonal(r, options);
    if (!proof.all_proved()) state.SkipWithError("the chain was not proved orthogonal");
  }
}
BENCHMARK(BM_ChainOrthogonalityProof)->DenseRange(3, 12, 3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dc::bench

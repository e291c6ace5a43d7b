// The normal form alone (no modular check): the paper's longest rule
// instance, and one entry of R*R^T for rotation chains, the work of
// `derivcheck matrix ... --prove orthogonal`. And one whole decision.

#include <benchmark/benchmark.h>

#include "bench_support.hpp"
#include "trig/decide.hpp"
#include "trig/normal_form.hpp"

namespace dc::bench {
namespace {

// Eq. (11), a13: law of cosines with four shifted angles.
const derivation::SphericalStep& step_a13() {
  for (const auto& step : paper().spherical_steps)
    if (step.id.text == "a13") return step;
  throw std::logic_error("the paper has no step a13");
}

void BM_NormalFormInstanceA13(benchmark::State& state) {
  const GiNaC::ex instance = step_a13().instance.value;
  for (auto _ : state) {
    trig::Budget budget;
    benchmark::DoNotOptimize(trig::normal_form(instance, budget));
  }
}
BENCHMARK(BM_NormalFormInstanceA13)->Unit(benchmark::kMicrosecond);

// Normal form and modular cross-check of "instance = result" for a13.
void BM_DecideInstanceA13(benchmark::State& state) {
  const GiNaC::ex instance = step_a13().instance.value;
  const GiNaC::ex result = step_a13().result.value;
  const trig::IdentityDecider decider;
  for (auto _ : state) benchmark::DoNotOptimize(decider.decide(instance, result));
}
BENCHMARK(BM_DecideInstanceA13)->Unit(benchmark::kMicrosecond);

// (R*R^T)_12 of the chain of n rotations, R already in normal form.
void BM_NormalFormChainGramEntry(benchmark::State& state) {
  expr::SymbolTable symbols;
  const methods::Matrix3 r = chain_matrix(static_cast<std::size_t>(state.range(0)), symbols);
  const GiNaC::ex entry = r[0][0] * r[1][0] + r[0][1] * r[1][1] + r[0][2] * r[1][2];
  for (auto _ : state) {
    trig::Budget budget(std::uint64_t{1} << 40);
    benchmark::DoNotOptimize(trig::simplify(entry, budget));
  }
}
BENCHMARK(BM_NormalFormChainGramEntry)->DenseRange(3, 12, 3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dc::bench

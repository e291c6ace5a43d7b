// The modular check: one identity of the paper (prime search included), and
// the O(n) orthogonality test of long rotation chains, with the exponent of
// n that Google Benchmark fits.

#include <benchmark/benchmark.h>

#include "bench_support.hpp"
#include "methods/modular_rotation.hpp"
#include "trig/modular_check.hpp"

namespace dc::bench {
namespace {

void BM_ModularCheckInstanceA22(benchmark::State& state) {
  const derivation::SphericalStep* a22 = nullptr;
  for (const auto& step : paper().spherical_steps)
    if (step.id.text == "a22") a22 = &step;
  if (a22 == nullptr) throw std::logic_error("the paper has no step a22");
  std::uint64_t seed = 1;
  for (auto _ : state) {
    // A new seed each time, as the decider derives one per identity.
    benchmark::DoNotOptimize(
        trig::modular_check(a22->instance.value, a22->result.value, seed++, 4));
  }
}
BENCHMARK(BM_ModularCheckInstanceA22)->Unit(benchmark::kMicrosecond);

void BM_ModularChainOrthogonality(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  methods::AngleChain chain;
  chain.axes = methods::parse_sequence(chain_sequence(n));
  for (std::size_t k = 0; k < n; ++k) chain.angle_of.push_back(k);
  chain.angle_count = n;
  const methods::ModularOptions options;  // 4 points mod a 127-bit prime
  for (auto _ : state) benchmark::DoNotOptimize(methods::check_orthogonal_modular(chain, options));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_ModularChainOrthogonality)
    ->RangeMultiplier(10)
    ->Range(10, 100'000)
    ->Complexity(benchmark::oN)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dc::bench

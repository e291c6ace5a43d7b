// One spherical step of the paper, checked alone: the kernel builds the
// construction and the reference matrix (BM_SphericalSetup times that part
// alone), then checks every claim of the step.

#include <benchmark/benchmark.h>

#include "bench_support.hpp"
#include "kernel/check.hpp"

namespace dc::bench {
namespace {

// The paper with only step `index` (none for index < 0).
std::shared_ptr<const derivation::Derivation> paper_with_step(int index) {
  auto model = std::make_shared<derivation::Derivation>(paper());
  std::vector<derivation::SphericalStep> kept;
  if (index >= 0) kept.push_back(paper().spherical_steps.at(static_cast<std::size_t>(index)));
  model->spherical_steps = std::move(kept);
  return model;
}

void BM_SphericalSetup(benchmark::State& state) {
  const auto model = paper_with_step(-1);
  for (auto _ : state) benchmark::DoNotOptimize(kernel::check(model));
}
BENCHMARK(BM_SphericalSetup)->Unit(benchmark::kMillisecond);

// Argument k: the paper's k-th step, eq. (3 + k).
void BM_SphericalStep(benchmark::State& state) {
  const auto model = paper_with_step(static_cast<int>(state.range(0)));
  state.SetLabel(model->spherical_steps.front().id.text + " (" +
                 model->spherical_steps.front().rule.text + ")");
  for (auto _ : state) {
    const kernel::CheckedDerivation checked = kernel::check(model);
    if (checked.verdict() != kernel::Verdict::proved) state.SkipWithError("step not proved");
  }
}
BENCHMARK(BM_SphericalStep)->DenseRange(0, 8)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dc::bench

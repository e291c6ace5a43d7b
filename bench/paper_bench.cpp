// The whole paper: load derivations/tewinkel-1963-spherical.toml and check
// it, the in-process part of `derivcheck verify` on that file.

#include <benchmark/benchmark.h>

#include "bench_support.hpp"
#include "derivation/loader.hpp"
#include "kernel/check.hpp"

namespace dc::bench {
namespace {

void BM_PaperLoadAndCheck(benchmark::State& state) {
  const std::string file = paper_file();
  for (auto _ : state) {
    auto model = std::make_shared<const derivation::Derivation>(derivation::load_file(file));
    const kernel::CheckedDerivation checked = kernel::check(model);
    if (checked.verdict() != kernel::Verdict::proved) state.SkipWithError("the paper not proved");
  }
}
BENCHMARK(BM_PaperLoadAndCheck)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dc::bench

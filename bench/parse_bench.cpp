// Parsing: the paper's nine rule instances with our own parser, and the
// whole derivation file (TOML, schema checks and every expression in it).

#include <benchmark/benchmark.h>

#include "bench_support.hpp"
#include "derivation/loader.hpp"
#include "expr/parser.hpp"

namespace dc::bench {
namespace {

void BM_ParseNineInstances(benchmark::State& state) {
  std::vector<std::string> texts;
  for (const auto& step : paper().spherical_steps) texts.push_back(step.instance.text);
  for (auto _ : state) {
    expr::SymbolTable symbols;
    for (const std::string& text : texts) {
      benchmark::DoNotOptimize(expr::parse_expression(text, symbols));
    }
  }
}
BENCHMARK(BM_ParseNineInstances)->Unit(benchmark::kMicrosecond);

void BM_LoadPaperFile(benchmark::State& state) {
  const std::string file = paper_file();
  for (auto _ : state) benchmark::DoNotOptimize(derivation::load_file(file));
}
BENCHMARK(BM_LoadPaperFile)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace dc::bench

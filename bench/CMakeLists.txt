# Benchmarks (issue 7): Google Benchmark programs for the kernel's parts, and
# the naive GiNaC normal form that bench/compare measures derivcheck against.
# Nothing here asserts a time; bench/compare runs everything and writes
# bench/results.md. Configure with -DDERIVCHECK_BENCH=ON. The programs here
# always build with warnings as errors, whatever DERIVCHECK_WERROR says.
find_package(benchmark REQUIRED)  # Debian: libbenchmark-dev

add_executable(derivcheck_bench
  bench_support.cpp
  parse_bench.cpp
  normal_form_bench.cpp
  modular_bench.cpp
  chain_bench.cpp
  spherical_bench.cpp
  paper_bench.cpp)
target_link_libraries(derivcheck_bench PRIVATE
  dc_kernel dc_derivation dc_methods benchmark::benchmark_main dc_warnings)
target_compile_definitions(derivcheck_bench PRIVATE DERIVCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Deliberately shares no code with derivcheck: GiNaC only.
add_executable(naive_normal_form naive_normal_form.cpp)
target_link_libraries(naive_normal_form PRIVATE dc_algebra dc_warnings)

# Runs one process and reports its wall time, CPU time and peak memory; libc
# only, so that its own resident set does not inflate the child's.
add_executable(measure_process measure_process.cpp)
target_link_libraries(measure_process PRIVATE dc_warnings)

foreach(target derivcheck_bench naive_normal_form measure_process)
  target_compile_options(${target} PRIVATE -Werror)
endforeach()

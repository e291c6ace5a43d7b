#pragma once
// Shared by the fuzz targets: what counts as a finding besides a crash,
// a sanitizer report, a timeout or running out of memory.

#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace dc::fuzz {

/// A broken invariant: prints it and aborts, which libFuzzer reports as a
/// crash and saves the input for.
[[noreturn]] inline void finding(std::string_view what, std::string_view detail = {}) {
  std::fprintf(stderr, "derivcheck fuzz finding: %.*s\n%.*s\n", static_cast<int>(what.size()),
               what.data(), static_cast<int>(detail.size()), detail.data());
  std::abort();
}

/// The fuzzer's bytes as text; they need not be UTF-8 nor free of NUL bytes.
inline std::string_view as_text(const unsigned char* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Proof work per decision: small, so that one input takes milliseconds and
/// the fuzzer explores instead of multiplying polynomials.
inline constexpr unsigned long long fuzz_work_units = 20'000;

}  // namespace dc::fuzz

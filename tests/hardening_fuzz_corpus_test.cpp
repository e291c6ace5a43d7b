// The fuzz targets' checks on every committed seed of fuzz/corpus/<target>/
// (the hostile inputs of issue 6, and every input a fuzzer once found), in
// the ordinary build: the corpus is a regression suite without clang.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/test_support.hpp"

// Each target defines LLVMFuzzerTestOneInput; here each gets its own name.
#define LLVMFuzzerTestOneInput fuzz_parser_one_input
#include "../fuzz/fuzz_parser.cpp"
#undef LLVMFuzzerTestOneInput
#define LLVMFuzzerTestOneInput fuzz_loader_one_input
#include "../fuzz/fuzz_loader.cpp"
#undef LLVMFuzzerTestOneInput
#define LLVMFuzzerTestOneInput fuzz_verify_one_input
#include "../fuzz/fuzz_verify.cpp"
#undef LLVMFuzzerTestOneInput

namespace dc::test {
namespace {

using OneInput = int (*)(const std::uint8_t*, std::size_t);

// Runs `one_input` on every file of fuzz/corpus/<target>/; a broken
// invariant aborts the test program, naming the input it was given.
std::size_t replay(const std::string& target, OneInput one_input) {
  std::vector<std::filesystem::path> seeds;
  for (const auto& entry :
       std::filesystem::directory_iterator(source_path("fuzz/corpus/" + target))) {
    seeds.push_back(entry.path());
  }
  std::sort(seeds.begin(), seeds.end());
  for (const auto& seed : seeds) {
    std::ifstream in(seed, std::ios::binary);
    const std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
    SCOPED_TRACE(seed.string());
    std::fprintf(stderr, "%s\n", seed.filename().c_str());
    EXPECT_EQ(one_input(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0);
  }
  return seeds.size();
}

TEST(HardeningFuzzCorpus, ParserSeeds) { EXPECT_GT(replay("parser", fuzz_parser_one_input), 60u); }

TEST(HardeningFuzzCorpus, LoaderSeeds) { EXPECT_GT(replay("loader", fuzz_loader_one_input), 40u); }

TEST(HardeningFuzzCorpus, VerifySeeds) { EXPECT_GT(replay("verify", fuzz_verify_one_input), 40u); }

}  // namespace
}  // namespace dc::test

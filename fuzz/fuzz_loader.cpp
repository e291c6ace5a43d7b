// Fuzz target: the derivation loader on arbitrary bytes. A LoadError whose
// lines are each one "fuzz.toml:LINE:COL: error: ..." line is the only way
// to reject input.

#include <cstddef>
#include <cstdint>
#include <string>

#include "derivation/loader.hpp"
#include "fuzz_support.hpp"

namespace {

using namespace dc;

// "fuzz.toml:12:7: error: message" with a positive line and column, on one line.
bool is_error_line(const std::string& line) {
  const std::string prefix = "fuzz.toml:";
  if (line.rfind(prefix, 0) != 0 || line.find('\n') != std::string::npos) return false;
  std::size_t at = prefix.size();
  for (int field = 0; field < 2; ++field) {
    const std::size_t digits_start = at;
    while (at < line.size() && line[at] >= '0' && line[at] <= '9') ++at;
    if (at == digits_start || line[digits_start] == '0' || at == line.size() || line[at] != ':') {
      return false;
    }
    ++at;
  }
  return line.compare(at, 8, " error: ") == 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)derivation::load_text(fuzz::as_text(data, size), "fuzz.toml");
  } catch (const derivation::LoadError& e) {
    if (e.lines().empty()) fuzz::finding("a LoadError without a line");
    for (const std::string& line : e.lines()) {
      if (!is_error_line(line)) fuzz::finding("a malformed error line", line);
    }
  }
  return 0;
}

#include "derivation/messages.hpp"

#include <cstdio>

namespace dc::derivation::detail {

bool is_control(unsigned char c) { return c < 0x20 || c == 0x7f; }

std::string printable(std::string_view text, std::size_t max_code_points) {
  std::string out;
  std::size_t code_points = 0;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if ((byte & 0xC0u) != 0x80u && code_points++ == max_code_points) {
      out += "…";
      break;
    }
    if (is_control(byte)) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", static_cast<unsigned>(byte));
      out += escaped;
    } else {
      out += c;
    }
  }
  return out;
}

std::string shown(std::string_view text) { return "'" + printable(text) + "'"; }

std::string key_phrase(std::string_view key) { return "'" + std::string(key) + "'"; }

}  // namespace dc::derivation::detail

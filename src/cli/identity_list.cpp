#include "cli/identity_list.hpp"

#include <algorithm>

namespace dc::cli {
namespace {

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// 1-based column of byte `offset` of `line`, counting code points.
std::size_t column_of(std::string_view line, std::size_t offset) {
  const std::string_view before = line.substr(0, offset);
  return 1 + static_cast<std::size_t>(std::count_if(before.begin(), before.end(), [](char c) {
           return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
         }));
}

// The side line[begin, end) without surrounding blanks, and its start.
struct Side {
  std::string text;
  std::size_t offset = 0;
};

Side trimmed(std::string_view line, std::size_t begin, std::size_t end) {
  while (begin < end && blank(line[begin])) ++begin;
  while (end > begin && blank(line[end - 1])) --end;
  return {std::string(line.substr(begin, end - begin)), begin};
}

}  // namespace

IdentityList split_identity_list(std::string_view text, const std::string& file) {
  IdentityList list;
  std::size_t number = 0;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t newline = std::min(text.find('\n', start), text.size());
    std::string_view line = text.substr(start, newline - start);
    start = newline + 1;
    ++number;
    line = line.substr(0, std::min(line.find('#'), line.size()));
    if (std::all_of(line.begin(), line.end(), blank)) continue;
    const auto at = [&](std::size_t offset) {
      return expr::SourcePosition{number, column_of(line, offset)};
    };
    const std::size_t equals = line.find('=');
    if (equals == std::string_view::npos) {
      const std::size_t first = static_cast<std::size_t>(
          std::find_if_not(line.begin(), line.end(), blank) - line.begin());
      list.problems.push_back(
          diag::error(file, at(first), "expected an identity `lhs = rhs`: there is no '='"));
      continue;
    }
    if (const std::size_t second = line.find('=', equals + 1); second != std::string_view::npos) {
      list.problems.push_back(
          diag::error(file, at(second), "a second '=': write one identity `lhs = rhs` a line"));
      continue;
    }
    const Side lhs = trimmed(line, 0, equals);
    const Side rhs = trimmed(line, equals + 1, line.size());
    if (lhs.text.empty() || rhs.text.empty()) {
      list.problems.push_back(
          diag::error(file, at(lhs.text.empty() ? equals : equals + 1),
                      lhs.text.empty() ? "nothing before '='" : "nothing after '='"));
      continue;
    }
    list.identities.push_back({number, lhs.text, rhs.text, at(lhs.offset), at(rhs.offset)});
  }
  return list;
}

}  // namespace dc::cli

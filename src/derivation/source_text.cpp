#include "derivation/source_text.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>

#include "derivation/messages.hpp"

namespace dc::derivation::detail {
namespace {

bool is_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0u) == 0x80u; }

std::string hex_byte(unsigned char byte) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "0x%02X", static_cast<unsigned>(byte));
  return buffer;
}

// The index just after the string starting at `start` (a quote), or the end of
// its line if it is not closed there (toml++ then reports it).
std::size_t skip_string(std::string_view text, std::size_t start) {
  const char quote = text[start];
  const bool basic = quote == '"';
  const std::string triple(3, quote);
  if (text.substr(start, 3) == triple) {
    for (std::size_t i = start + 3; i < text.size(); ++i) {
      if (basic && text[i] == '\\') {
        ++i;
      } else if (text.substr(i, 3) == triple) {
        i += 3;
        // Up to two more quotes belong to the content: """a"""" is 'a"'.
        for (int extra = 0; extra < 2 && i < text.size() && text[i] == quote; ++extra) ++i;
        return i;
      }
    }
    return text.size();
  }
  for (std::size_t i = start + 1; i < text.size(); ++i) {
    if (text[i] == '\n') return i;
    if (basic && text[i] == '\\' && i + 1 < text.size() && text[i + 1] != '\n') {
      ++i;
    } else if (text[i] == quote) {
      return i + 1;
    }
  }
  return text.size();
}

std::string with_article(std::string_view toml_type) {
  if (toml_type == "integer" || toml_type == "array") return "an " + std::string(toml_type);
  return "a " + std::string(toml_type);
}

// toml++ reports a duplicate key at its value ("a = 2" at the 2); point at the
// key instead and say plainly what is wrong.
std::optional<Problem> duplicate_key_problem(std::string_view description, SourcePosition position,
                                             const SourceText& source) {
  constexpr std::string_view prefix =
      "Error while parsing key-value pair: cannot redefine existing ";
  if (!description.starts_with(prefix) || !description.ends_with("'")) return std::nullopt;
  const std::string_view rest = description.substr(prefix.size());
  const std::size_t quote = rest.find(" '");
  if (quote == std::string_view::npos) return std::nullopt;
  const std::string_view type = rest.substr(0, quote);
  const std::string_view key = rest.substr(quote + 2, rest.size() - quote - 3);
  Problem problem{
      position, "duplicate key " + shown(key) + " (already defined as " + with_article(type) + ")"};
  // Walk back from the value over "KEY = " to the key as written.
  const std::string_view text = source.text();
  auto offset = source.offset_of(position);
  if (!offset) return problem;
  std::size_t i = *offset;
  while (i > 0 && (text[i - 1] == ' ' || text[i - 1] == '\t')) --i;
  if (i == 0 || text[i - 1] != '=') return problem;
  --i;
  while (i > 0 && (text[i - 1] == ' ' || text[i - 1] == '\t')) --i;
  if (i >= key.size() && text.substr(i - key.size(), key.size()) == key) {
    problem.position = source.position_at(i - key.size());
  }
  return problem;
}

}  // namespace

SourceText::SourceText(std::string_view text) : text_(text) {
  // toml++ skips a byte order mark without counting it as a column.
  const std::size_t start = text.starts_with("\xEF\xBB\xBF") ? 3 : 0;
  line_first_code_point_.push_back(0);
  for (std::size_t i = start; i < text.size(); ++i) {
    if (is_continuation(text[i])) continue;
    code_points_.push_back(i);
    if (text[i] == '\n') line_first_code_point_.push_back(code_points_.size());
  }
}

std::optional<std::size_t> SourceText::offset_of(SourcePosition p) const {
  if (p.line == 0 || p.line > line_first_code_point_.size() || p.column == 0) {
    return std::nullopt;
  }
  const std::size_t line_end =
      p.line < line_first_code_point_.size() ? line_first_code_point_[p.line] : code_points_.size();
  const std::size_t index = line_first_code_point_[p.line - 1] + p.column - 1;
  if (index < line_end) return code_points_[index];
  if (index == code_points_.size()) return text_.size();
  return std::nullopt;
}

SourcePosition SourceText::position_at(std::size_t offset) const {
  const auto code_point = static_cast<std::size_t>(
      std::lower_bound(code_points_.begin(), code_points_.end(), offset) - code_points_.begin());
  const auto next_line =
      std::upper_bound(line_first_code_point_.begin(), line_first_code_point_.end(), code_point);
  const auto line = static_cast<std::size_t>(next_line - line_first_code_point_.begin());
  return {line, code_point - line_first_code_point_[line - 1] + 1};
}

std::optional<Problem> first_invalid_utf8(const SourceText& source) {
  const std::string_view text = source.text();
  for (std::size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    if (lead < 0x80) {
      ++i;
      continue;
    }
    std::size_t length = 0;
    std::uint32_t code_point = 0;
    if (lead >= 0xC2 && lead <= 0xDF) {
      length = 2;
      code_point = lead & 0x1Fu;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
      length = 3;
      code_point = lead & 0x0Fu;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
      length = 4;
      code_point = lead & 0x07u;
    } else {
      return Problem{source.position_at(i),
                     "invalid UTF-8 byte " + hex_byte(lead) + " (derivation files are UTF-8)"};
    }
    bool valid = i + length <= text.size();
    for (std::size_t k = 1; valid && k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      valid = (next & 0xC0u) == 0x80u;
      code_point = (code_point << 6) | (next & 0x3Fu);
    }
    const bool overlong =
        (length == 3 && code_point < 0x800) || (length == 4 && code_point < 0x10000);
    if (!valid || overlong || code_point > 0x10FFFF ||
        (code_point >= 0xD800 && code_point <= 0xDFFF)) {
      return Problem{source.position_at(i), "invalid UTF-8 sequence starting with byte " +
                                                hex_byte(lead) + " (derivation files are UTF-8)"};
    }
    i += length;
  }
  return std::nullopt;
}

std::optional<Problem> check_nesting(const SourceText& source) {
  constexpr std::size_t max_key_parts = 16;
  constexpr std::size_t max_nesting = 64;
  const std::string_view text = source.text();
  std::size_t depth = 0;
  std::size_t dots = 0;  // since the last '=', ',', bracket or newline
  bool line_start = true;
  bool in_header = false;
  for (std::size_t i = text.starts_with("\xEF\xBB\xBF") ? 3 : 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ' ' || c == '\t' || c == '\r') continue;
    if (c == '\n') {
      line_start = true;
      dots = 0;
      continue;
    }
    if (c == '#') {
      const std::size_t end = text.find('\n', i);
      i = (end == std::string_view::npos ? text.size() : end) - 1;
      continue;
    }
    if (c == '"' || c == '\'') {
      i = skip_string(text, i) - 1;
      line_start = false;
      continue;
    }
    if (c == '.' && ++dots >= max_key_parts) {
      return Problem{source.position_at(i),
                     "a dotted key of more than " + std::to_string(max_key_parts) + " parts"};
    }
    if (c == '=' || c == ',') dots = 0;
    if (c == '[' || c == '{') {
      dots = 0;
      if (c == '[' && depth == 0 && line_start) {
        in_header = true;  // [table] or [[array-of-tables]]
        if (i + 1 < text.size() && text[i + 1] == '[') ++i;
      } else if (++depth > max_nesting) {
        return Problem{source.position_at(i), "arrays and inline tables nested deeper than " +
                                                  std::to_string(max_nesting) + " levels"};
      }
    }
    if (c == ']' || c == '}') {
      dots = 0;
      if (c == ']' && in_header) {
        in_header = false;
        if (i + 1 < text.size() && text[i + 1] == ']') ++i;
      } else if (depth > 0) {
        --depth;
      }
    }
    line_start = false;
  }
  return std::nullopt;
}

Problem describe_parse_error(const toml::parse_error& error, const SourceText& source) {
  const SourcePosition position = position_of(error.source().begin);
  if (auto duplicate = duplicate_key_problem(error.description(), position, source)) {
    return *duplicate;
  }
  return {position, std::string(error.description())};
}

std::variant<toml::table, Problem> parse_document(const SourceText& source) {
  if (auto problem = first_invalid_utf8(source)) return *problem;
  if (auto problem = check_nesting(source)) return *problem;
  try {
    return toml::parse(source.text());
  } catch (const toml::parse_error& error) {
    return describe_parse_error(error, source);
  }
}

}  // namespace dc::derivation::detail

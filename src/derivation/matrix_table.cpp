#include "derivation/matrix_table.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "diag/diagnostic.hpp"
#include "expr/parser.hpp"
#include "expr/source_position.hpp"
#include "io/regular_file.hpp"

namespace dc::derivation {
namespace {

using Json = nlohmann::ordered_json;
using expr::SourcePosition;

diag::Diagnostic error_at(const std::string& file, SourcePosition p, std::string message) {
  return diag::Diagnostic{file, p, diag::Severity::error, std::move(message), {}};
}

[[noreturn]] void fail(const std::string& file, SourcePosition p, const std::string& message) {
  throw LoadError({error_at(file, p, message)});
}

// Every error of one file, reported in file order.
class ErrorList {
 public:
  explicit ErrorList(std::string file) : file_(std::move(file)) {}
  void add(SourcePosition p, std::string message) {
    errors_.push_back(error_at(file_, p, std::move(message)));
  }
  void throw_if_any() {
    if (errors_.empty()) return;
    std::stable_sort(errors_.begin(), errors_.end(), [](const auto& a, const auto& b) {
      return std::pair(a.position.line, a.position.column) <
             std::pair(b.position.line, b.position.column);
    });
    throw LoadError(errors_);
  }

 private:
  std::string file_;
  std::vector<diag::Diagnostic> errors_;
};

// The file's bytes: a regular file only (opening a FIFO would block), within
// the size limit; io's reasons worded for a table.
std::string read_file(const std::string& path, std::size_t max_bytes) {
  try {
    return io::read_regular_file(path, max_bytes);
  } catch (const io::ReadError& e) {
    if (e.reason() != io::ReadError::Reason::not_regular) fail(path, {1, 1}, e.message());
    fail(path, {1, 1},
         e.file_type() == io::FileType::directory
             ? "this is a directory, not a JSON file"
             : "this is not a regular file; the table is read from a regular file only");
  }
}

// ----------------------------------------------------------------------------
// Positions in the JSON text. nlohmann::json keeps none, so after it has
// accepted the text, a small scanner finds where each value of the first
// levels starts, by JSON pointer ("/matrix/1/2").

SourcePosition position_of(std::string_view text, std::size_t offset) {
  SourcePosition p{1, 1};
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0u) != 0x80u) {
      ++p.column;  // columns count code points, not UTF-8 continuation bytes
    }
  }
  return p;
}

class ValueLocator {
 public:
  /// `text` must be valid JSON (nlohmann has parsed it).
  explicit ValueLocator(std::string_view text) : text_(text) {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") i_ = 3;  // a byte order mark
    value("", 0);
  }
  [[nodiscard]] std::size_t offset(const std::string& pointer) const {
    const auto it = offsets_.find(pointer);
    return it == offsets_.end() ? 0 : it->second;
  }
  /// Where the key of an object member starts (its opening quote).
  [[nodiscard]] std::size_t key_offset(const std::string& pointer) const {
    const auto it = key_offsets_.find(pointer);
    return it == key_offsets_.end() ? offset(pointer) : it->second;
  }
  /// Object keys that occur more than once, with the offset of the repeat.
  [[nodiscard]] const std::vector<std::pair<std::string, std::size_t>>& duplicates() const {
    return duplicates_;
  }

 private:
  static constexpr std::size_t max_depth = 3;  // /matrix/i/j

  void skip_space() {
    while (i_ < text_.size() && std::strchr(" \t\r\n", text_[i_]) != nullptr && text_[i_] != '\0')
      ++i_;
  }
  void skip_string() {
    for (++i_; i_ < text_.size() && text_[i_] != '"'; ++i_)
      if (text_[i_] == '\\') ++i_;
    ++i_;
  }
  std::string key() {
    const std::size_t start = i_;
    skip_string();
    return nlohmann::json::parse(text_.substr(start, i_ - start)).get<std::string>();
  }
  // A nested value below max_depth, skipped without recursion.
  void skip_nested() {
    std::size_t depth = 0;
    do {
      const char c = text_[i_];
      if (c == '"') {
        skip_string();
        continue;
      }
      if (c == '[' || c == '{') ++depth;
      if (c == ']' || c == '}') --depth;
      ++i_;
    } while (depth > 0 && i_ < text_.size());
  }
  void value(const std::string& pointer, std::size_t depth) {
    skip_space();
    offsets_[pointer] = i_;
    const char open = text_[i_];
    if (open == '"') return skip_string();
    if (open != '[' && open != '{') {
      while (i_ < text_.size() && std::strchr(",]} \t\r\n", text_[i_]) == nullptr) ++i_;
      return;
    }
    if (depth == max_depth) return skip_nested();
    const char close = open == '{' ? '}' : ']';
    std::set<std::string> keys;
    ++i_;
    skip_space();
    for (std::size_t index = 0; text_[i_] != close; ++index) {
      std::string name = std::to_string(index);
      if (open == '{') {
        const std::size_t at = i_;
        name = key();
        if (!keys.insert(name).second) duplicates_.emplace_back(pointer + "/" + name, at);
        key_offsets_[pointer + "/" + name] = at;
        skip_space();
        ++i_;  // ':'
      }
      value(pointer + "/" + name, depth + 1);
      skip_space();
      if (text_[i_] == ',') {
        ++i_;
        skip_space();
      }
    }
    ++i_;
  }

  std::string_view text_;
  std::size_t i_ = 0;
  std::map<std::string, std::size_t> offsets_;
  std::map<std::string, std::size_t> key_offsets_;
  std::vector<std::pair<std::string, std::size_t>> duplicates_;
};

// ----------------------------------------------------------------------------
// The table

bool is_identifier(std::string_view name) {
  auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  if (name.empty() || !letter(name.front())) return false;
  for (const char c : name)
    if (!letter(c) && !digit(c)) return false;
  return true;
}

// Keys of `derivcheck matrix --format json` that identify does not read.
const std::set<std::string, std::less<>> ignored_keys{"sequence", "convention", "passive", "proof"};

}  // namespace

MatrixTable read_matrix_table(std::string_view text, const std::string& file,
                              const LoadLimits& limits) {
  Json json;
  try {
    json = Json::parse(text);
  } catch (const Json::parse_error& e) {
    // nlohmann's message repeats its own (byte-counting) position; keep the
    // reason and give the position in our line:column (code points).
    std::string message = e.what();
    if (const auto at = message.find(": ", message.find("column")); at != std::string::npos)
      message = message.substr(at + 2);
    fail(file, position_of(text, e.byte == 0 ? 0 : e.byte - 1), "invalid JSON: " + message);
  }
  const ValueLocator locator(text);
  const auto at = [&](const std::string& pointer) {
    return position_of(text, locator.offset(pointer));
  };
  ErrorList errors(file);
  const auto error = [&](const std::string& pointer, const std::string& message) {
    errors.add(at(pointer), message);
  };
  for (const auto& [pointer, offset] : locator.duplicates()) {
    errors.add(position_of(text, offset), "duplicate key '" + pointer.substr(1) + "'");
  }
  if (!json.is_object())
    fail(file, at(""), "expected a JSON object with \"angles\" and \"matrix\"");
  for (const auto& item : json.items()) {
    if (item.key() != "angles" && item.key() != "matrix" && ignored_keys.count(item.key()) == 0) {
      errors.add(position_of(text, locator.key_offset("/" + item.key())),
                 "unknown key '" + item.key() +
                     "'; identify reads \"angles\" and \"matrix\" (and ignores the other keys of "
                     "`derivcheck matrix --format json`)");
    }
  }

  MatrixTable table;
  const auto angles = json.find("angles");
  if (angles == json.end()) {
    error("",
          "missing key \"angles\": the three angle names, e.g. [\"omega\", \"phi\", \"kappa\"]");
  } else if (!angles->is_array() || angles->size() != 3) {
    error("/angles",
          "\"angles\" must be an array of three angle names" +
              std::string(angles->is_array() ? ", not " + std::to_string(angles->size()) : ""));
  } else {
    std::set<std::string> seen;
    for (std::size_t k = 0; k < 3; ++k) {
      const std::string pointer = "/angles/" + std::to_string(k);
      if (!(*angles)[k].is_string()) {
        error(pointer, "an angle name must be a string");
        continue;
      }
      std::string name;
      try {
        name = expression_angle_name((*angles)[k].get<std::string>());
      } catch (const std::invalid_argument& e) {
        error(pointer, e.what());
        continue;
      }
      if (!seen.insert(name).second) {
        error(pointer, "angle '" + name + "' is named twice");
      } else {
        table.names[k] = name;
      }
    }
  }
  const auto matrix = json.find("matrix");
  const auto row_of_strings = [](const Json& row) {
    if (!row.is_array() || row.size() != 3) return false;
    for (const auto& e : row)
      if (!e.is_string()) return false;
    return true;
  };
  if (matrix == json.end()) {
    error("", "missing key \"matrix\": three rows of three expressions");
  } else if (!matrix->is_array() || matrix->size() != 3) {
    error("/matrix", "\"matrix\" must be an array of three rows");
  } else {
    for (std::size_t i = 0; i < 3; ++i) {
      if (!row_of_strings((*matrix)[i])) {
        error("/matrix/" + std::to_string(i),
              "row " + std::to_string(i + 1) + " must be an array of three strings (expressions)");
      }
    }
  }
  errors.throw_if_any();

  for (std::size_t k = 0; k < 3; ++k) table.angles[k] = table.symbols.declare(table.names[k]);
  table.symbols.set_open(false);  // an unknown name in an entry is an error
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      const std::string pointer = "/matrix/" + std::to_string(i) + "/" + std::to_string(j);
      const std::string entry = (*matrix)[i][j].get<std::string>();
      const std::size_t start = locator.offset(pointer);
      // Without escapes the string's characters are the file's, so the
      // parser's columns are file columns; with escapes they are not.
      const bool verbatim =
          text.substr(start, text.find('"', start + 1) - start).find('\\') == std::string::npos;
      const SourcePosition origin = verbatim ? position_of(text, start + 1) : SourcePosition{1, 1};
      try {
        table.matrix[i][j] =
            expr::parse_expression(entry, table.symbols, limits.expressions, origin);
      } catch (const expr::SourceError& e) {
        const std::string label = "a" + std::to_string(i + 1) + std::to_string(j + 1);
        if (verbatim) {
          errors.add(e.position(), label + ": " + e.what());
        } else {
          errors.add(at(pointer), label + " (column " + std::to_string(e.position().column) +
                                      " of the string with its escapes read): " + e.what());
        }
      }
    }
  }
  errors.throw_if_any();
  return table;
}

MatrixTable load_matrix_table(const std::string& path, const LoadLimits& limits) {
  const std::string text = read_file(path, limits.max_file_bytes);
  return read_matrix_table(text, path, limits);
}

std::string expression_angle_name(const std::string& name) {
  if (auto greek = expr::greek_letter_name(name)) return *greek;
  if (expr::is_reserved_name(name)) {
    throw std::invalid_argument("'" + name +
                                "' is reserved in the expression syntax and cannot name an angle");
  }
  if (!is_identifier(name)) {
    throw std::invalid_argument(
        "angle name '" + name +
        "' is not an identifier (ASCII letters, digits and _, not starting with a digit, or one "
        "Greek letter)");
  }
  return name;
}

}  // namespace dc::derivation

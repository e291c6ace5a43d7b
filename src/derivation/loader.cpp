#include "derivation/loader.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

#include <toml++/toml.h>

#include "expr/parser.hpp"

namespace dc::derivation {
namespace {

// ---------------------------------------------------------------- messages

bool is_control(unsigned char c) { return c < 0x20 || c == 0x7f; }

// User text for an error line: control characters escaped (an error stays on
// one line) and long text cut to `max_code_points`.
std::string printable(std::string_view text, std::size_t max_code_points = 60) {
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

// "x*, y*, z*", at most `max_names` of them: a hostile file may have
// thousands, and a message per name listing them all would be quadratic.
constexpr std::size_t max_names_shown = 20;

template <typename Names>
std::string joined(const Names& names, std::size_t max_names = max_names_shown) {
  std::string out;
  std::size_t i = 0;
  for (const auto& name : names) {
    if (i == max_names) return out + ", …";
    out += (i++ == 0 ? "" : ", ") + printable(name);
  }
  return out;
}

std::string type_phrase(toml::node_type type) {
  switch (type) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

// The key as the user wrote it, for messages: 'figure'.
std::string key_phrase(std::string_view key) { return "'" + std::string(key) + "'"; }

// ---------------------------------------------------------------- positions

SourcePosition position_of(const toml::source_position& p) { return {p.line, p.column}; }
SourcePosition position_of(const toml::node& node) { return position_of(node.source().begin); }
SourcePosition position_of(const toml::key& key) { return position_of(key.source().begin); }

struct Problem {
  SourcePosition position;
  std::string message;
};

diag::Diagnostic error_at(const std::string& name, SourcePosition position,
                          const std::string& message) {
  return {name, position, diag::Severity::error, printable(message, SIZE_MAX), {}};
}

// The schema errors of one file, reported together in file order.
class Problems {
 public:
  void add(SourcePosition position, std::string message) {
    problems_.push_back({position, std::move(message)});
  }
  [[nodiscard]] bool empty() const { return problems_.empty(); }

  [[nodiscard]] std::vector<diag::Diagnostic> diagnostics(const std::string& name,
                                                          std::size_t max_errors) const {
    std::vector<Problem> sorted = problems_;
    std::stable_sort(sorted.begin(), sorted.end(), [](const Problem& a, const Problem& b) {
      return std::pair(a.position.line, a.position.column) <
             std::pair(b.position.line, b.position.column);
    });
    const std::size_t reported = std::min(sorted.size(), std::max<std::size_t>(max_errors, 1));
    std::vector<diag::Diagnostic> diagnostics;
    for (std::size_t i = 0; i < reported; ++i) {
      diagnostics.push_back(error_at(name, sorted[i].position, sorted[i].message));
    }
    if (reported < sorted.size()) {
      diagnostics.push_back(error_at(
          name, sorted[reported].position,
          "too many errors: " + std::to_string(sorted.size() - reported) + " more not shown"));
    }
    return diagnostics;
  }

 private:
  std::vector<Problem> problems_;
};

// The file's text, to find a toml++ position (1-based line, column in code
// points) in it and back, in logarithmic time: a file may be one long line.
class SourceText {
 public:
  explicit SourceText(std::string_view text) : text_(text) {
    // toml++ skips a byte order mark without counting it as a column.
    const std::size_t start = text.starts_with("\xEF\xBB\xBF") ? 3 : 0;
    line_first_code_point_.push_back(0);
    for (std::size_t i = start; i < text.size(); ++i) {
      if (is_continuation(text[i])) continue;
      code_points_.push_back(i);
      if (text[i] == '\n') line_first_code_point_.push_back(code_points_.size());
    }
  }

  [[nodiscard]] std::string_view text() const { return text_; }

  /// The byte offset of `p` (the text's size for the end of the text), or
  /// nullopt if the text has no such position.
  [[nodiscard]] std::optional<std::size_t> offset_of(SourcePosition p) const {
    if (p.line == 0 || p.line > line_first_code_point_.size() || p.column == 0) {
      return std::nullopt;
    }
    const std::size_t line_end = p.line < line_first_code_point_.size()
                                     ? line_first_code_point_[p.line]
                                     : code_points_.size();
    const std::size_t index = line_first_code_point_[p.line - 1] + p.column - 1;
    if (index < line_end) return code_points_[index];
    if (index == code_points_.size()) return text_.size();
    return std::nullopt;
  }

  /// The position of the byte at `offset`.
  [[nodiscard]] SourcePosition position_at(std::size_t offset) const {
    const auto code_point = static_cast<std::size_t>(
        std::lower_bound(code_points_.begin(), code_points_.end(), offset) - code_points_.begin());
    const auto next_line =
        std::upper_bound(line_first_code_point_.begin(), line_first_code_point_.end(), code_point);
    const auto line = static_cast<std::size_t>(next_line - line_first_code_point_.begin());
    return {line, code_point - line_first_code_point_[line - 1] + 1};
  }

 private:
  static bool is_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0u) == 0x80u; }

  std::string_view text_;
  std::vector<std::size_t> code_points_;            ///< byte offset of each code point
  std::vector<std::size_t> line_first_code_point_;  ///< index into code_points_ per line
};

std::string hex_byte(unsigned char byte) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "0x%02X", static_cast<unsigned>(byte));
  return buffer;
}

// toml++ rejects invalid UTF-8 too, but at the code point before the bad
// byte; this finds the bad byte itself.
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

// toml++ recurses once per level of the document's tree and overflows the
// stack at about 40,000 levels (an 80 KB file of `a.a.a.…a = 1`). Bounding
// dotted keys and the nesting of arrays and inline tables bounds the tree's
// depth far below that; derivation files need only a few levels.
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

Problem describe_parse_error(const toml::parse_error& error, const SourceText& source) {
  const SourcePosition position = position_of(error.source().begin);
  if (auto duplicate = duplicate_key_problem(error.description(), position, source)) {
    return *duplicate;
  }
  return {position, std::string(error.description())};
}

// ---------------------------------------------------------------- names

bool is_identifier(std::string_view name) {
  const auto letter = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
  };
  if (name.empty() || !letter(name[0])) return false;
  return std::all_of(name.begin(), name.end(),
                     [&](char c) { return letter(c) || (c >= '0' && c <= '9'); });
}

// Why `name` cannot be a symbol of the expression syntax, or nullopt if it can.
std::optional<std::string> symbol_name_problem(std::string_view name) {
  if (expr::is_reserved_name(name)) {
    return "is reserved in expressions (sin, cos, tan, sqrt, pi, deg)";
  }
  if (!is_identifier(name)) {
    std::string problem =
        "is not an identifier (ASCII letters, digits and '_', not starting "
        "with a digit)";
    if (auto ascii = expr::greek_letter_name(name)) problem += "; write '" + *ascii + "'";
    return problem;
  }
  return std::nullopt;
}

// Point, matrix and product labels: any non-empty string without spaces.
bool is_label(std::string_view label) {
  return !label.empty() && std::none_of(label.begin(), label.end(), [](char c) {
    return c == ' ' || is_control(static_cast<unsigned char>(c));
  });
}

int axis_index(char axis) { return axis - 'x'; }

// ---------------------------------------------------------------- tables

using Entry = std::pair<const toml::key*, const toml::node*>;

// toml++ tables are sorted by key; the format is ordered (points refer to
// points above them, angles are declared in order).
std::vector<Entry> entries_in_file_order(const toml::table& table) {
  std::vector<Entry> entries;
  for (const auto& [key, node] : table) entries.emplace_back(&key, &node);
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    const SourcePosition pa = position_of(*a.first);
    const SourcePosition pb = position_of(*b.first);
    return std::pair(pa.line, pa.column) < std::pair(pb.line, pb.column);
  });
  return entries;
}

// One table of the file being read: knows its allowed keys, so that the rest
// are reported as unknown, and who it is, for "step 'a31' has no 'rule'".
class TableReader {
 public:
  TableReader(Problems& problems, const toml::table& table, SourcePosition position,
              std::string where, std::string subject, std::vector<std::string_view> keys)
      : problems_(problems),
        table_(table),
        position_(position),
        where_(std::move(where)),
        subject_(std::move(subject)),
        keys_(std::move(keys)) {}

  [[nodiscard]] const toml::node* optional(std::string_view key) const { return table_.get(key); }

  /// The value of `key`; if absent, reports it at the table's position.
  const toml::node* required(std::string_view key) const {
    const toml::node* node = table_.get(key);
    if (node == nullptr) problems_.add(position_, subject_ + " has no " + key_phrase(key));
    return node;
  }

  [[nodiscard]] SourcePosition key_position(std::string_view key) const {
    const auto it = table_.find(key);
    return it == table_.end() ? position_ : position_of(it->first);
  }

  [[nodiscard]] SourcePosition position() const { return position_; }
  [[nodiscard]] const std::string& subject() const { return subject_; }
  void set_subject(std::string subject) { subject_ = std::move(subject); }

  void report_unknown_keys() const {
    for (const auto& [key, node] : table_) {
      if (std::find(keys_.begin(), keys_.end(), key.str()) != keys_.end()) continue;
      problems_.add(position_of(key), "unknown key " + shown(key.str()) + " " + where_ +
                                          "; expected one of: " + expected_keys());
    }
  }

 private:
  [[nodiscard]] std::string expected_keys() const {
    std::string out;
    for (const auto key : keys_) out += (out.empty() ? "" : ", ") + std::string(key);
    return out;
  }

  Problems& problems_;
  const toml::table& table_;
  SourcePosition position_;
  std::string where_;
  std::string subject_;
  std::vector<std::string_view> keys_;
};

// Names that must be unique within one kind, such as step ids.
class UniqueNames {
 public:
  explicit UniqueNames(std::string kind) : kind_(std::move(kind)) {}

  /// Records `name`; reports it if it was used before.
  void add(const Name& name, Problems& problems) {
    const auto [it, inserted] = first_use_.emplace(name.text, name.position);
    if (!inserted) {
      problems.add(name.position, "duplicate " + kind_ + " " + shown(name.text) +
                                      " (first at line " + std::to_string(it->second.line) + ")");
    }
  }

 private:
  std::string kind_;
  std::map<std::string, SourcePosition, std::less<>> first_use_;
};

constexpr std::array<std::string_view, 3> method_names{"spherical", "substitution",
                                                       "matrix-product"};

std::vector<std::string_view> top_level_keys(std::optional<Method> method) {
  std::vector<std::string_view> keys{"format", "title",     "source", "method",
                                     "note",   "reference", "angles"};
  const std::vector<std::string_view> spherical{"axes", "points", "steps", "derives"};
  const std::vector<std::string_view> matrix_product{"rotation-matrix", "matrices", "products",
                                                     "derives"};
  const std::vector<std::string_view> substitution{"coordinates", "rotations"};
  if (!method || *method == Method::spherical) {
    keys.insert(keys.end(), spherical.begin(), spherical.end());
  }
  if (!method || *method == Method::matrix_product) {
    keys.insert(keys.end(), matrix_product.begin(), matrix_product.end());
  }
  if (!method || *method == Method::substitution) {
    keys.insert(keys.end(), substitution.begin(), substitution.end());
  }
  if (method && *method != Method::spherical) keys.push_back("steps");
  if (!method) keys.push_back("derives");
  return keys;
}

// ---------------------------------------------------------------- the loader

// Reads one parsed TOML document into a Derivation, collecting every schema
// error. Symbols are declared before any expression is parsed: the angles,
// then (for substitution) the coordinates, each in file order.
class Loader {
 public:
  Loader(std::string_view text, const std::string& name, const LoadLimits& limits)
      : source_(text), name_(name), limits_(limits) {
    derivation_.symbols = std::make_shared<expr::SymbolTable>(false);
  }

  Derivation load() {
    if (auto problem = first_invalid_utf8(source_)) fail(*problem);
    if (auto problem = check_nesting(source_)) fail(*problem);
    toml::table root;
    try {
      root = toml::parse(source_.text());
    } catch (const toml::parse_error& error) {
      fail(describe_parse_error(error, source_));
    }
    read_document(root);
    if (!problems_.empty()) throw LoadError(problems_.diagnostics(name_, limits_.max_errors));
    derivation_.file = name_;
    return std::move(derivation_);
  }

 private:
  [[noreturn]] void fail(const Problem& problem) const {
    throw LoadError({error_at(name_, problem.position, problem.message)});
  }

  void report(const toml::node& node, std::string message) {
    problems_.add(position_of(node), std::move(message));
  }

  // ------------------------------------------------------------ values
  // Each returns nullopt (or nullptr) for an absent value, silently (the
  // TableReader reports missing keys), or a wrong one, reported at the value.

  std::optional<std::string> read_string(const toml::node* node, const std::string& what) {
    if (node == nullptr) return std::nullopt;
    if (const auto* string = node->as_string()) return string->get();
    report(*node, what + " must be a string, not " + type_phrase(node->type()));
    return std::nullopt;
  }

  std::optional<Name> read_name(const toml::node* node, const std::string& what) {
    auto text = read_string(node, what);
    if (!text) return std::nullopt;
    return Name{std::move(*text), position_of(*node)};
  }

  std::optional<std::int64_t> read_integer(const toml::node* node, const std::string& what) {
    if (node == nullptr) return std::nullopt;
    if (const auto* integer = node->as_integer()) return integer->get();
    report(*node, what + " must be an integer, not " + type_phrase(node->type()));
    return std::nullopt;
  }

  const toml::array* read_array(const toml::node* node, const std::string& what) {
    if (node == nullptr) return nullptr;
    if (const auto* array = node->as_array()) return array;
    report(*node, what + " must be an array, not " + type_phrase(node->type()));
    return nullptr;
  }

  const toml::table* read_table(const toml::node* node, const std::string& what) {
    if (node == nullptr) return nullptr;
    if (const auto* table = node->as_table()) return table;
    report(*node, what + " must be a table, not " + type_phrase(node->type()));
    return nullptr;
  }

  // An expression: a single-line literal string, parsed with the file's
  // symbols; its position is that of its first character, after the quote.
  std::optional<Expression> read_expression(const toml::node* node, const std::string& what) {
    if (node == nullptr) return std::nullopt;
    const auto* string = node->as_string();
    if (string == nullptr) {
      report(*node, what + " must be an expression in a literal string ('...'), not " +
                        type_phrase(node->type()));
      return std::nullopt;
    }
    const std::string& text = string->get();
    const SourcePosition quote = position_of(*node);
    if (auto problem = literal_string_problem(quote, text, what)) {
      report(*node, *problem);
      return std::nullopt;
    }
    const SourcePosition origin{quote.line, quote.column + 1};
    try {
      expr::Parsed parsed =
          expr::parse_written(text, *derivation_.symbols, limits_.expressions, origin);
      return Expression{text, std::move(parsed.value), origin, std::move(parsed.syntax)};
    } catch (const expr::SourceError& error) {
      problems_.add(error.position(), error.what());
      return std::nullopt;
    }
  }

  // Why the string `text` at `quote` is not a single-line literal string, as
  // the raw file shows it; positions inside the string are exact only then.
  std::optional<std::string> literal_string_problem(SourcePosition quote, const std::string& text,
                                                    const std::string& what) const {
    const std::string_view file = source_.text();
    const auto offset = source_.offset_of(quote);
    if (!offset || *offset >= file.size()) return "cannot find " + what + " in the file's text";
    if (file[*offset] == '"') {
      return what +
             " is a \"double-quoted\" string; write expressions in literal strings ('...') so "
             "positions inside them are exact";
    }
    if (file.substr(*offset, 3) == "'''") {
      return what +
             " is a multi-line string; write expressions on one line, in a literal "
             "string ('...')";
    }
    if (file[*offset] != '\'' || file.substr(*offset + 1, text.size()) != text) {
      return "cannot find " + what + " in the file's text";
    }
    return std::nullopt;
  }

  // An array of strings.
  std::optional<std::vector<Name>> read_names(const toml::node* node, const std::string& what) {
    const toml::array* array = read_array(node, what);
    if (array == nullptr) return std::nullopt;
    std::vector<Name> names;
    bool all_strings = true;
    for (const toml::node& element : *array) {
      if (auto name = read_name(&element, "each entry of " + what)) {
        names.push_back(std::move(*name));
      } else {
        all_strings = false;
      }
    }
    if (!all_strings) return std::nullopt;
    return names;
  }

  // `names` has exactly `count` entries (`noun`s); reports at `node` if not.
  bool has_count(const toml::node& node, const std::vector<Name>& names, std::size_t count,
                 const std::string& what, const std::string& noun) {
    if (names.size() == count) return true;
    report(node, what + " must name " + std::to_string(count) + " " + noun + ", not " +
                     std::to_string(names.size()));
    return false;
  }

  // Reports the second use of each name used twice.
  bool all_distinct(const std::vector<Name>& names, const std::string& what) {
    bool distinct = true;
    std::set<std::string_view> seen;
    for (const Name& name : names) {
      if (seen.insert(name.text).second) continue;
      problems_.add(name.position, what + " names " + shown(name.text) + " twice");
      distinct = false;
    }
    return distinct;
  }

  std::optional<char> read_axis(const toml::node* node) {
    auto name = read_name(node, "'axis'");
    if (!name) return std::nullopt;
    if (name->text == "x" || name->text == "y" || name->text == "z") return name->text[0];
    problems_.add(name->position, "'axis' must be \"x\", \"y\" or \"z\", not " + shown(name->text));
    return std::nullopt;
  }

  // The array of tables at `key` ([[steps]]), each entry checked to be a table.
  std::vector<const toml::table*> read_table_array(const toml::node* node, std::string_view key) {
    if (node == nullptr) return {};
    const std::string what = key_phrase(key);
    const toml::array* array = node->as_array();
    if (array == nullptr) {
      report(*node, what + " must be an array of tables ([[" + std::string(key) + "]]), not " +
                        type_phrase(node->type()));
      return {};
    }
    if (array->empty()) {
      report(*node, what + " is empty; write at least one [[" + std::string(key) + "]] table");
    }
    std::vector<const toml::table*> tables;
    for (const toml::node& element : *array) {
      if (const auto* table = read_table(&element, "each entry of " + what)) {
        tables.push_back(table);
      }
    }
    return tables;
  }

  // ------------------------------------------------------------ the document

  void read_document(const toml::table& root) {
    const std::optional<Method> method = read_method(root.get("method"));
    TableReader top(problems_, root, SourcePosition{1, 1},
                    method
                        ? "at the top level of a " + std::string(to_string(*method)) + " derivation"
                        : std::string("at the top level"),
                    "the file", top_level_keys(method));
    (void)top.required("method");
    if (auto format = read_integer(top.required("format"), "'format'"); format && *format != 1) {
      report(*top.optional("format"), "unsupported format " + std::to_string(*format) +
                                          "; this derivcheck reads format = 1");
    }
    if (auto title = read_string(top.required("title"), "'title'")) derivation_.title = *title;
    if (auto source = read_string(top.required("source"), "'source'")) {
      derivation_.source = *source;
    }
    if (auto note = read_string(top.optional("note"), "'note'")) derivation_.note = *note;

    declare_angles(root);
    if (method == Method::substitution) declare_coordinates(root);
    read_angles(top.required("angles"));
    read_reference(top.optional("reference"));

    if (method == Method::spherical || method == Method::matrix_product) {
      read_derives(top.optional("derives"));
    }
    if (method == Method::spherical) read_spherical(top);
    if (method == Method::matrix_product) read_matrix_product(top);
    if (method == Method::substitution) read_substitution(top);
    top.report_unknown_keys();
  }

  // derives = ["a11", "a12"]: the subset of the a_ij the file derives, each
  // an entry of the rotation matrix, none twice, at least one.
  void read_derives(const toml::node* node) {
    auto names = read_names(node, "'derives'");
    if (!names) return;
    if (names->empty()) {
      report(*node,
             "'derives' is empty; name the entries the file derives, e.g. derives = [\"a11\"], "
             "or leave it out to derive all nine");
      return;
    }
    bool valid = true;
    for (const Name& name : *names) {
      const std::string& t = name.text;
      const auto index = [](char c) { return c >= '1' && c <= '3'; };
      if (t.size() == 3 && t[0] == 'a' && index(t[1]) && index(t[2])) continue;
      problems_.add(name.position,
                    "each entry of 'derives' must be an entry of the rotation matrix, a11 to a33, "
                    "not " +
                        shown(t));
      valid = false;
    }
    if (!all_distinct(*names, "'derives'") || !valid) return;
    derivation_.derives = std::move(*names);
    derivation_.derives_position = position_of(*node);
  }

  std::optional<Method> read_method(const toml::node* node) {
    auto name = read_name(node, "'method'");
    if (!name) return std::nullopt;
    const auto known = std::find(method_names.begin(), method_names.end(), name->text);
    if (known == method_names.end()) {
      problems_.add(name->position, "unknown method " + shown(name->text) +
                                        " (methods: " + joined(method_names) + ")");
      return std::nullopt;
    }
    const auto method = static_cast<Method>(known - method_names.begin());
    derivation_.method = method;
    derivation_.method_position = name->position;
    return method;
  }

  // ------------------------------------------------------------ symbols

  // Declares every well-formed angle name, in file order, before any
  // expression is parsed (read_angles reports the ill-formed ones).
  void declare_angles(const toml::table& root) {
    const toml::node* node = root.get("angles");
    const toml::table* angles = node == nullptr ? nullptr : node->as_table();
    if (angles == nullptr) return;
    for (const auto& [key, value] : entries_in_file_order(*angles)) {
      if (symbol_name_problem(key->str())) continue;
      std::string tex;
      if (const toml::table* table = value->as_table()) {
        if (const toml::node* tex_node = table->get("tex"); tex_node && tex_node->is_string()) {
          tex = tex_node->as_string()->get();
        }
      }
      derivation_.symbols->declare(std::string(key->str()), tex);
      angle_names_.insert(std::string(key->str()));
    }
  }

  // Declares the well-formed coordinate names of `coordinates` and of each
  // rotation's `to`, in file order (read_substitution reports the rest).
  void declare_coordinates(const toml::table& root) {
    const auto declare_all = [&](const toml::node* names) {
      const toml::array* array = names == nullptr ? nullptr : names->as_array();
      if (array == nullptr) return;
      for (const toml::node& element : *array) {
        const auto* name = element.as_string();
        if (name == nullptr || symbol_name_problem(name->get())) continue;
        if (!angle_names_.contains(name->get())) derivation_.symbols->declare(name->get());
      }
    };
    declare_all(root.get("coordinates"));
    const toml::node* rotations = root.get("rotations");
    if (rotations == nullptr || !rotations->is_array()) return;
    for (const toml::node& rotation : *rotations->as_array()) {
      if (const auto* table = rotation.as_table()) declare_all(table->get("to"));
    }
  }

  void read_angles(const toml::node* node) {
    const toml::table* angles = read_table(node, "'angles'");
    if (angles == nullptr) return;
    if (angles->empty()) {
      report(*angles, "[angles] declares no angle; declare at least one, as [angles.omega]");
      return;
    }
    for (const auto& [key, value] : entries_in_file_order(*angles)) {
      Angle angle;
      angle.name = {std::string(key->str()), position_of(*key)};
      const std::string subject = "angle " + shown(angle.name.text);
      if (auto problem = symbol_name_problem(angle.name.text)) {
        problems_.add(angle.name.position, subject + " " + *problem);
      }
      const toml::table* table = read_table(value, subject);
      if (table == nullptr) continue;
      TableReader reader(problems_, *table, position_of(*table),
                         "in [angles." + printable(angle.name.text) + "]", subject,
                         {"tex", "domain"});
      if (auto tex = read_string(reader.required("tex"), "'tex'")) angle.tex = *tex;
      if (auto domain = read_domain(reader.required("domain"))) {
        angle.lower = std::move(domain->first);
        angle.upper = std::move(domain->second);
      }
      reader.report_unknown_keys();
      derivation_.angles.push_back(std::move(angle));
    }
  }

  std::optional<std::pair<Expression, Expression>> read_domain(const toml::node* node) {
    const toml::array* array = read_array(node, "'domain'");
    if (array == nullptr) return std::nullopt;
    if (array->size() != 2) {
      report(*array, "'domain' must have 2 entries, the lower and the upper bound, not " +
                         std::to_string(array->size()));
      return std::nullopt;
    }
    auto lower = read_expression(array->get(0), "the lower bound of 'domain'");
    auto upper = read_expression(array->get(1), "the upper bound of 'domain'");
    if (!lower || !upper) return std::nullopt;
    return std::pair{std::move(*lower), std::move(*upper)};
  }

  // reference = { sequence = "xyz", convention = "intrinsic", angles = [...] }:
  // checked here so that the kernel can compute the matrix without surprises.
  void read_reference(const toml::node* node) {
    const toml::table* table = read_table(node, "'reference'");
    if (table == nullptr) return;
    Reference reference;
    reference.position = position_of(*table);
    TableReader reader(problems_, *table, reference.position, "in 'reference'", "'reference'",
                       {"sequence", "convention", "angles"});
    const auto sequence = read_name(reader.required("sequence"), "'sequence'");
    const bool valid_sequence = sequence && is_axis_sequence(sequence->text);
    if (sequence && !valid_sequence) {
      problems_.add(sequence->position,
                    "'sequence' must be axis letters x, y and z, as in \"xyz\", not " +
                        shown(sequence->text));
    }
    if (sequence) reference.sequence = *sequence;
    if (auto convention = read_name(reader.required("convention"), "'convention'")) {
      if (convention->text != "intrinsic" && convention->text != "extrinsic") {
        problems_.add(
            convention->position,
            "'convention' must be \"intrinsic\" or \"extrinsic\", not " + shown(convention->text));
      }
      reference.convention = std::move(*convention);
    }
    if (auto angles = read_names(reader.required("angles"), "'angles'")) {
      for (const Name& angle : *angles) check_known_angle(angle);
      if (valid_sequence && angles->size() != sequence->text.size()) {
        report(*reader.optional("angles"),
               "'angles' must name one angle per letter of 'sequence' (" +
                   std::to_string(sequence->text.size()) + "), not " +
                   std::to_string(angles->size()));
      }
      reference.angles = std::move(*angles);
    }
    reader.report_unknown_keys();
    derivation_.reference = std::move(reference);
  }

  static bool is_axis_sequence(std::string_view text) {
    return !text.empty() && text.find_first_not_of("xyz") == std::string_view::npos;
  }

  void check_known_angle(const Name& name) {
    if (angle_names_.contains(name.text)) return;
    std::vector<std::string> angles;
    for (const Angle& angle : derivation_.angles) {
      if (angles.size() > max_names_shown) break;
      angles.push_back(angle.name.text);
    }
    problems_.add(name.position,
                  "unknown angle " + shown(name.text) + " (angles: " + joined(angles) + ")");
  }

  // ------------------------------------------------------------ spherical

  void read_spherical(const TableReader& top) {
    read_points(top.required("points"));
    read_axes(top.required("axes"));
    read_spherical_steps(top.required("steps"));
  }

  void read_points(const toml::node* node) {
    const toml::table* points = read_table(node, "'points'");
    if (points == nullptr) return;
    const std::vector<Entry> entries = entries_in_file_order(*points);
    if (entries.empty()) report(*points, "[points] defines no point");
    for (const auto& [key, value] : entries) all_points_.insert(std::string(key->str()));
    points_known_ = true;
    for (const auto& [key, value] : entries) {
      read_point(*key, *value);
      defined_points_.push_back(std::string(key->str()));
      defined_point_set_.insert(std::string(key->str()));
    }
  }

  void read_point(const toml::key& key, const toml::node& value) {
    Point point;
    point.name = {std::string(key.str()), position_of(key)};
    const std::string subject = "point " + shown(point.name.text);
    if (!is_label(point.name.text)) {
      problems_.add(point.name.position,
                    "point label " + shown(point.name.text) + " must be non-empty, without spaces");
    }
    const toml::table* table = value.as_table();
    if (table == nullptr) {
      report(value, subject +
                        " must be a table, as { axis = \"x\" } or { rotate = \"x*\", about = "
                        "\"z*\", angle = 'phi' }, not " +
                        type_phrase(value.type()));
      return;
    }
    TableReader reader(problems_, *table, point.name.position, "in " + subject, subject,
                       {"axis", "rotate", "about", "angle", "note"});
    const toml::node* axis = reader.optional("axis");
    const bool rotated =
        reader.optional("rotate") || reader.optional("about") || reader.optional("angle");
    if (axis != nullptr) {
      for (const std::string_view key_name : {"rotate", "about", "angle"}) {
        if (reader.optional(key_name) == nullptr) continue;
        problems_.add(reader.key_position(key_name),
                      subject + " has both 'axis' and " + key_phrase(key_name) +
                          "; give either axis, or rotate, about and angle");
        break;
      }
      point.kind = Point::Kind::axis;
      if (auto letter = read_axis(axis)) point.axis = *letter;
    } else if (!rotated) {
      problems_.add(point.name.position,
                    subject +
                        " is neither an original axis (axis = \"x\") nor a rotated point "
                        "(rotate, about and angle)");
    } else {
      point.kind = Point::Kind::rotated;
      if (auto rotate = read_name(reader.required("rotate"), "'rotate'")) {
        check_earlier_point(*rotate);
        point.rotate = std::move(*rotate);
      }
      if (auto about = read_name(reader.required("about"), "'about'")) {
        check_earlier_point(*about);
        point.about = std::move(*about);
      }
      point.angle = read_expression(reader.required("angle"), "'angle'");
    }
    if (auto note = read_string(reader.optional("note"), "'note'")) point.note = *note;
    reader.report_unknown_keys();
    derivation_.points.push_back(std::move(point));
  }

  // A rotated point may only refer to points defined above it.
  void check_earlier_point(const Name& reference) {
    if (defined_point_set_.contains(reference.text)) return;
    if (all_points_.contains(reference.text)) {
      problems_.add(reference.position, "point " + shown(reference.text) +
                                            " is used before it is defined (points may only "
                                            "refer to points above them)");
      return;
    }
    problems_.add(
        reference.position,
        "unknown point " + shown(reference.text) +
            (defined_points_.empty() ? " (no point is defined above it)"
                                     : " (defined so far: " + joined(defined_points_) + ")"));
  }

  void check_known_point(const Name& reference) {
    if (!points_known_ || all_points_.contains(reference.text)) return;
    problems_.add(reference.position, "unknown point " + shown(reference.text) +
                                          " (points: " + joined(defined_points_) + ")");
  }

  enum class Count { exactly, at_least };
  enum class Repeats { allowed, forbidden };

  // An array of `count` known points (or at least `count`).
  std::optional<std::vector<Name>> read_points_list(const toml::node* node, std::string_view key,
                                                    std::size_t count, Repeats repeats,
                                                    Count how = Count::exactly) {
    const std::string what = key_phrase(key);
    auto names = read_names(node, what);
    if (!names) return std::nullopt;
    const bool at_least = how == Count::at_least;
    if (at_least && names->size() < count) {
      report(*node, what + " must name at least " + std::to_string(count) + " points, not " +
                        std::to_string(names->size()));
      return std::nullopt;
    }
    if (!at_least && !has_count(*node, *names, count, what, "points")) return std::nullopt;
    if (repeats == Repeats::forbidden) all_distinct(*names, what);
    for (const Name& name : *names) check_known_point(name);
    return names;
  }

  void read_axes(const toml::node* node) {
    const toml::table* axes = read_table(node, "'axes'");
    if (axes == nullptr) return;
    TableReader reader(problems_, *axes, position_of(*axes), "in [axes]", "[axes]", {"new", "old"});
    if (auto names = read_points_list(reader.required("new"), "new", 3, Repeats::forbidden)) {
      std::copy(names->begin(), names->end(), derivation_.new_axes.begin());
    }
    if (auto names = read_points_list(reader.required("old"), "old", 3, Repeats::forbidden)) {
      std::copy(names->begin(), names->end(), derivation_.old_axes.begin());
    }
    reader.report_unknown_keys();
  }

  // A step's id, checked unique; names the step in later messages.
  void read_step_id(TableReader& reader, Name& id, UniqueNames& ids, const std::string& kind) {
    auto name = read_name(reader.required("id"), "'id'");
    if (!name) return;
    ids.add(*name, problems_);
    reader.set_subject(kind + " " + shown(name->text));
    id = std::move(*name);
  }

  void read_spherical_steps(const toml::node* node) {
    UniqueNames ids("step id");
    for (const toml::table* table : read_table_array(node, "steps")) {
      SphericalStep step;
      step.position = position_of(*table);
      TableReader reader(problems_, *table, step.position, "in [[steps]]", "this step",
                         {"id", "equation", "figure", "target", "arc", "triangle", "transcribed",
                          "rule", "instance", "result", "text", "claims"});
      read_step_id(reader, step.id, ids, "step");
      if (auto equation = read_string(reader.required("equation"), "'equation'")) {
        step.equation = *equation;
      }
      step.figure = read_figure(reader.optional("figure"));
      if (auto target = read_name(reader.required("target"), "'target'")) {
        check_rotation_matrix_entry(*target);
        step.target = std::move(*target);
      }
      if (auto arc = read_points_list(reader.required("arc"), "arc", 2, Repeats::allowed)) {
        std::copy(arc->begin(), arc->end(), step.arc.begin());
      }
      if (auto triangle =
              read_points_list(reader.required("triangle"), "triangle", 3, Repeats::forbidden)) {
        step.triangle = std::move(*triangle);
      }
      if (auto rule = read_name(reader.required("rule"), "'rule'")) {
        check_rule(*rule);
        step.rule = std::move(*rule);
      }
      if (auto instance = read_expression(reader.required("instance"), "'instance'")) {
        step.instance = std::move(*instance);
      }
      if (auto result = read_expression(reader.required("result"), "'result'")) {
        step.result = std::move(*result);
      }
      if (auto text = read_string(reader.optional("transcribed"), "'transcribed'")) {
        step.transcribed = *text;
      }
      if (auto text = read_string(reader.optional("text"), "'text'")) step.text = *text;
      step.claims = read_claims(reader.optional("claims"), reader.subject());
      reader.report_unknown_keys();
      derivation_.spherical_steps.push_back(std::move(step));
    }
  }

  std::optional<int> read_figure(const toml::node* node) {
    const auto figure = read_integer(node, "'figure'");
    if (!figure) return std::nullopt;
    if (*figure < 1 || *figure > INT_MAX) {
      report(*node, "'figure' must be a positive integer, not " + std::to_string(*figure));
      return std::nullopt;
    }
    return static_cast<int>(*figure);
  }

  void check_rotation_matrix_entry(const Name& target) {
    const std::string& t = target.text;
    const auto index = [](char c) { return c >= '1' && c <= '3'; };
    if (t.size() == 3 && t[0] == 'a' && index(t[1]) && index(t[2])) return;
    problems_.add(target.position,
                  "'target' must be an entry of the rotation matrix, a11 to a33, not " + shown(t));
  }

  void check_rule(const Name& rule) {
    if (std::find(rule_names.begin(), rule_names.end(), rule.text) != rule_names.end()) return;
    problems_.add(rule.position,
                  "unknown rule " + shown(rule.text) + " (rules: " + joined(rule_names) + ")");
  }

  std::vector<Claim> read_claims(const toml::node* node, const std::string& step) {
    std::vector<Claim> claims;
    if (node == nullptr) return claims;
    const toml::array* array = node->as_array();
    if (array == nullptr) {
      report(*node, "'claims' must be an array of tables ([[steps.claims]]), not " +
                        type_phrase(node->type()));
      return claims;
    }
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::table* table = read_table(array->get(i), "each entry of 'claims'");
      if (table == nullptr) continue;
      if (auto claim = read_claim(*table, "claim " + std::to_string(i + 1) + " of " + step)) {
        claims.push_back(std::move(*claim));
      }
    }
    return claims;
  }

  std::optional<Claim> read_claim(const toml::table& table, const std::string& subject) {
    Claim claim;
    claim.position = position_of(table);
    TableReader reader(problems_, table, claim.position, "in [[steps.claims]]", subject,
                       {"arc", "angle", "right-angle", "pole", "equator", "value", "why"});
    const std::optional<std::string_view> kind = claim_kind(reader);
    if (auto why = read_string(reader.required("why"), "'why'")) {
      if (why->empty()) report(*reader.optional("why"), "'why' must not be empty");
      claim.why = *why;
    }
    reader.report_unknown_keys();
    if (!kind) return std::nullopt;

    const bool has_value = *kind == "arc" || *kind == "angle";
    if (!has_value && reader.optional("value") != nullptr) {
      problems_.add(reader.key_position("value"), "'value' is only for arc and angle claims");
    }
    if (*kind != "pole" && reader.optional("equator") != nullptr) {
      problems_.add(reader.key_position("equator"), "'equator' is only for pole claims");
    }
    if (has_value) claim.value = read_expression(reader.required("value"), "'value'");

    if (*kind == "pole") {
      claim.kind = Claim::Kind::pole;
      auto pole = read_name(reader.optional("pole"), "'pole'");
      auto equator = read_points_list(reader.required("equator"), "equator", 2, Repeats::forbidden,
                                      Count::at_least);
      if (!pole || !equator) return std::nullopt;
      check_known_point(*pole);
      claim.points.push_back(std::move(*pole));
      claim.points.insert(claim.points.end(), equator->begin(), equator->end());
    } else {
      claim.kind = *kind == "arc"     ? Claim::Kind::arc
                   : *kind == "angle" ? Claim::Kind::angle
                                      : Claim::Kind::right_angle;
      auto points =
          read_points_list(reader.optional(*kind), *kind, *kind == "arc" ? 2 : 3, Repeats::allowed);
      if (!points) return std::nullopt;
      claim.points = std::move(*points);
    }
    return claim;
  }

  // The one key of arc, angle, right-angle and pole that the claim has.
  std::optional<std::string_view> claim_kind(const TableReader& reader) {
    std::vector<std::string_view> present;
    for (const std::string_view key : {"arc", "angle", "right-angle", "pole"}) {
      if (reader.optional(key) != nullptr) present.push_back(key);
    }
    if (present.empty()) {
      problems_.add(reader.position(), reader.subject() +
                                           " states nothing; give one of 'arc', 'angle', "
                                           "'right-angle' or 'pole'");
      return std::nullopt;
    }
    std::stable_sort(present.begin(), present.end(), [&](std::string_view a, std::string_view b) {
      const SourcePosition pa = reader.key_position(a);
      const SourcePosition pb = reader.key_position(b);
      return std::pair(pa.line, pa.column) < std::pair(pb.line, pb.column);
    });
    if (present.size() > 1) {
      problems_.add(reader.key_position(present[1]),
                    reader.subject() + " has both " + key_phrase(present[0]) + " and " +
                        key_phrase(present[1]) + "; a claim states one thing");
      return std::nullopt;
    }
    return present[0];
  }

  // ------------------------------------------------------------ matrix-product

  void read_matrix_product(const TableReader& top) {
    auto rotation_matrix = read_name(top.required("rotation-matrix"), "'rotation-matrix'");
    read_matrices(top.required("matrices"));
    read_products(top.required("products"));
    if (rotation_matrix) {
      check_known_product(*rotation_matrix);
      derivation_.rotation_matrix = std::move(*rotation_matrix);
    }
    read_product_steps(top.required("steps"));
  }

  void read_matrices(const toml::node* node) {
    const toml::table* matrices = read_table(node, "'matrices'");
    if (matrices == nullptr) return;
    if (matrices->empty()) report(*matrices, "[matrices] defines no matrix");
    for (const auto& [key, value] : entries_in_file_order(*matrices)) {
      ElementaryMatrix matrix;
      matrix.name = {std::string(key->str()), position_of(*key)};
      matrix_names_.insert(matrix.name.text);
      const std::string subject = "matrix " + shown(matrix.name.text);
      if (!is_label(matrix.name.text)) {
        problems_.add(matrix.name.position, subject + " must be named without spaces");
      }
      const toml::table* table = read_table(value, subject);
      if (table == nullptr) continue;
      matrix.position = position_of(*table);
      TableReader reader(problems_, *table, matrix.position,
                         "in [matrices." + printable(matrix.name.text) + "]", subject,
                         {"axis", "angle", "entries"});
      if (auto axis = read_axis(reader.required("axis"))) matrix.axis = *axis;
      if (auto angle = read_expression(reader.required("angle"), "'angle'")) {
        matrix.angle = std::move(*angle);
      }
      if (auto entries = read_entries(reader.required("entries"))) {
        matrix.entries = std::move(*entries);
      }
      reader.report_unknown_keys();
      derivation_.matrices.push_back(std::move(matrix));
    }
  }

  std::optional<MatrixText> read_entries(const toml::node* node) {
    const toml::array* rows = read_array(node, "'entries'");
    if (rows == nullptr) return std::nullopt;
    bool complete = rows->size() == 3;
    if (!complete) {
      report(*rows, "'entries' must have 3 rows, not " + std::to_string(rows->size()));
    }
    MatrixText entries;
    for (std::size_t r = 0; r < std::min<std::size_t>(rows->size(), 3); ++r) {
      const std::string row_name = "row " + std::to_string(r + 1) + " of 'entries'";
      const toml::array* row = read_array(rows->get(r), row_name);
      if (row == nullptr) {
        complete = false;
        continue;
      }
      if (row->size() != 3) {
        report(*row, row_name + " must have 3 entries, not " + std::to_string(row->size()));
        complete = false;
      }
      for (std::size_t c = 0; c < std::min<std::size_t>(row->size(), 3); ++c) {
        auto entry = read_expression(row->get(c), "entry (" + std::to_string(r + 1) + ", " +
                                                      std::to_string(c + 1) + ") of 'entries'");
        if (entry) {
          entries[r][c] = std::move(*entry);
        } else {
          complete = false;
        }
      }
    }
    if (!complete) return std::nullopt;
    return entries;
  }

  void read_products(const toml::node* node) {
    const std::vector<const toml::table*> tables = read_table_array(node, "products");
    for (const toml::table* table : tables) {
      const toml::node* name = table->get("name");
      if (name != nullptr && name->is_string()) all_products_.insert(name->as_string()->get());
    }
    products_known_ = node != nullptr && node->is_array();
    UniqueNames names("product name");
    for (const toml::table* table : tables) {
      Product product;
      product.position = position_of(*table);
      TableReader reader(problems_, *table, product.position, "in [[products]]", "this product",
                         {"name", "factors"});
      if (auto name = read_name(reader.required("name"), "'name'")) {
        reader.set_subject("product " + shown(name->text));
        names.add(*name, problems_);
        if (matrix_names_.contains(name->text)) {
          problems_.add(name->position,
                        "product " + shown(name->text) + " has the name of a matrix");
        } else if (!is_label(name->text)) {
          problems_.add(name->position, reader.subject() + " must be named without spaces");
        }
        product.name = std::move(*name);
      }
      if (auto factors = read_names(reader.required("factors"), "'factors'")) {
        if (factors->empty()) {
          report(*reader.optional("factors"), "'factors' must name at least one matrix or product");
        }
        for (const Name& factor : *factors) check_factor(factor);
        product.factors = std::move(*factors);
      }
      reader.report_unknown_keys();
      if (!product.name.text.empty() && defined_product_set_.insert(product.name.text).second) {
        defined_products_.push_back(product.name.text);
      }
      derivation_.products.push_back(std::move(product));
    }
  }

  // A factor is an elementary matrix or a product defined above.
  void check_factor(const Name& factor) {
    if (matrix_names_.contains(factor.text) || defined_product_set_.contains(factor.text)) return;
    if (all_products_.contains(factor.text)) {
      problems_.add(factor.position, "product " + shown(factor.text) +
                                         " is used before it is defined (a product's factors "
                                         "are matrices or products above it)");
      return;
    }
    problems_.add(
        factor.position,
        "unknown factor " + shown(factor.text) + " (matrices: " + joined(matrix_names_) +
            (defined_products_.empty() ? "" : "; products so far: " + joined(defined_products_)) +
            ")");
  }

  void check_known_product(const Name& name) {
    if (!products_known_ || all_products_.contains(name.text)) return;
    problems_.add(name.position, "unknown product " + shown(name.text) +
                                     " (products: " + joined(all_products_) + ")");
  }

  void read_product_steps(const toml::node* node) {
    UniqueNames ids("step id");
    for (const toml::table* table : read_table_array(node, "steps")) {
      ProductStep step;
      step.position = position_of(*table);
      TableReader reader(problems_, *table, step.position, "in [[steps]]", "this step",
                         {"id", "equation", "product", "target", "instance", "result"});
      read_step_id(reader, step.id, ids, "step");
      if (auto equation = read_string(reader.required("equation"), "'equation'")) {
        step.equation = *equation;
      }
      if (auto product = read_name(reader.required("product"), "'product'")) {
        check_known_product(*product);
        step.product = std::move(*product);
      }
      if (auto target = read_name(reader.required("target"), "'target'")) {
        check_product_entry(*target);
        step.target = std::move(*target);
      }
      if (auto instance = read_expression(reader.required("instance"), "'instance'")) {
        step.instance = std::move(*instance);
      }
      if (auto result = read_expression(reader.required("result"), "'result'")) {
        step.result = std::move(*result);
      }
      reader.report_unknown_keys();
      derivation_.product_steps.push_back(std::move(step));
    }
  }

  void check_product_entry(const Name& target) {
    const std::string& t = target.text;
    const auto index = [](char c) { return c >= '1' && c <= '3'; };
    if (t.size() == 3 && t[0] >= 'a' && t[0] <= 'z' && index(t[1]) && index(t[2])) return;
    problems_.add(target.position,
                  "'target' must be a lowercase letter and a row and a column from 1 to 3, as "
                  "p12, not " +
                      shown(t));
  }

  // ------------------------------------------------------------ substitution

  using Frame = std::array<std::string, 3>;

  void read_substitution(const TableReader& top) {
    std::optional<Frame> frame = read_coordinates(top.required("coordinates"));
    frame = read_rotations(top.required("rotations"), std::move(frame));
    read_substitution_steps(top.required("steps"), frame);
  }

  // A coordinate name: a symbol of the expression syntax, not an angle's.
  bool check_coordinate_name(const Name& name) {
    const std::string subject = "coordinate " + shown(name.text);
    if (auto problem = symbol_name_problem(name.text)) {
      problems_.add(name.position, subject + " " + *problem);
      return false;
    }
    if (angle_names_.contains(name.text)) {
      problems_.add(name.position, subject + " is also the name of an angle");
      return false;
    }
    return true;
  }

  std::optional<Frame> read_coordinates(const toml::node* node) {
    auto names = read_names(node, "'coordinates'");
    if (!names || !has_count(*node, *names, 3, "'coordinates'", "coordinates")) {
      return std::nullopt;
    }
    bool valid = all_distinct(*names, "'coordinates'");
    for (const Name& name : *names) valid = check_coordinate_name(name) && valid;
    for (std::size_t i = 0; i < 3; ++i) {
      derivation_.coordinates[i] = (*names)[i];
      used_coordinates_.insert((*names)[i].text);
    }
    if (!valid) return std::nullopt;
    return Frame{(*names)[0].text, (*names)[1].text, (*names)[2].text};
  }

  // Reads the rotations in order; returns the last one's `to` (if readable).
  std::optional<Frame> read_rotations(const toml::node* node, std::optional<Frame> frame) {
    UniqueNames ids("rotation id");
    bool first = true;
    for (const toml::table* table : read_table_array(node, "rotations")) {
      frame = read_rotation(*table, frame, first, ids);
      first = false;
    }
    return frame;
  }

  std::optional<Frame> read_rotation(const toml::table& table, const std::optional<Frame>& before,
                                     bool first, UniqueNames& ids) {
    PlaneRotation rotation;
    rotation.position = position_of(table);
    TableReader reader(problems_, table, rotation.position, "in [[rotations]]", "this rotation",
                       {"id", "axis", "angle", "from", "to", "equations", "text"});
    read_step_id(reader, rotation.id, ids, "rotation");
    const std::optional<char> axis = read_axis(reader.required("axis"));
    if (axis) rotation.axis = *axis;
    if (auto angle = read_expression(reader.required("angle"), "'angle'")) {
      rotation.angle = std::move(*angle);
    }
    if (auto from = read_frame(reader.required("from"), "'from'")) {
      std::copy(from->begin(), from->end(), rotation.from.begin());
      if (before && !same_frame(*from, *before)) {
        report(*reader.optional("from"),
               std::string(first ? "'from' of the first rotation must be the 'coordinates'"
                                 : "'from' must be the previous rotation's 'to'") +
                   " [" + joined(*before) + "]");
      }
    }
    std::optional<Frame> after;
    std::vector<std::string> new_names;
    if (auto to = read_frame(reader.required("to"), "'to'")) {
      std::copy(to->begin(), to->end(), rotation.to.begin());
      if (axis) new_names = check_new_coordinates(*to, *axis, before ? before : frame_of(rotation));
      after = Frame{(*to)[0].text, (*to)[1].text, (*to)[2].text};
    }
    if (auto equations =
            read_equations(reader.required("equations"), new_names, reader.subject())) {
      rotation.equations = std::move(*equations);
    }
    if (auto text = read_string(reader.optional("text"), "'text'")) rotation.text = *text;
    reader.report_unknown_keys();
    derivation_.rotations.push_back(std::move(rotation));
    return after;
  }

  std::optional<std::vector<Name>> read_frame(const toml::node* node, const std::string& what) {
    auto names = read_names(node, what);
    if (!names || !has_count(*node, *names, 3, what, "coordinates")) return std::nullopt;
    return names;
  }

  static bool same_frame(const std::vector<Name>& names, const Frame& frame) {
    return names[0].text == frame[0] && names[1].text == frame[1] && names[2].text == frame[2];
  }

  static std::optional<Frame> frame_of(const PlaneRotation& rotation) {
    if (rotation.from[0].text.empty()) return std::nullopt;
    return Frame{rotation.from[0].text, rotation.from[1].text, rotation.from[2].text};
  }

  // `to` keeps the coordinate along the axis and names two new ones; returns
  // the new ones (the keys `equations` must have).
  std::vector<std::string> check_new_coordinates(const std::vector<Name>& to, char axis,
                                                 const std::optional<Frame>& before) {
    static constexpr std::array<std::string_view, 3> ordinal{"first", "second", "third"};
    const auto kept = static_cast<std::size_t>(axis_index(axis));
    if (before && to[kept].text != (*before)[kept]) {
      problems_.add(to[kept].position,
                    std::string("the coordinate along the ") + axis + " axis keeps its name: the " +
                        std::string(ordinal[kept]) + " entry of 'to' must be " +
                        shown((*before)[kept]) + ", not " + shown(to[kept].text));
    }
    std::vector<std::string> new_names;
    for (std::size_t i = 0; i < 3; ++i) {
      if (i == kept) continue;
      const Name& name = to[i];
      if (!check_coordinate_name(name)) continue;
      if (used_coordinates_.contains(name.text)) {
        problems_.add(name.position, "coordinate " + shown(name.text) +
                                         " is not new; a rotation names two new coordinates "
                                         "besides the one along its axis");
        continue;
      }
      new_names.push_back(name.text);
    }
    used_coordinates_.insert(new_names.begin(), new_names.end());
    return new_names;
  }

  // equations.<new coordinate> = '...' for exactly the rotation's two new
  // coordinates (any keys if those are unknown), in file order.
  std::optional<std::vector<std::pair<Name, Expression>>> read_equations(
      const toml::node* node, const std::vector<std::string>& new_names,
      const std::string& subject) {
    const toml::table* table = read_table(node, "'equations'");
    if (table == nullptr) return std::nullopt;
    std::vector<std::pair<Name, Expression>> equations;
    for (const auto& [key, value] : entries_in_file_order(*table)) {
      Name name{std::string(key->str()), position_of(*key)};
      if (!new_names.empty() &&
          std::find(new_names.begin(), new_names.end(), name.text) == new_names.end()) {
        problems_.add(name.position,
                      "unknown key " + shown(name.text) +
                          " in 'equations'; expected the new coordinates of this rotation: " +
                          joined(new_names));
        continue;
      }
      if (auto expression = read_expression(value, "'equations." + name.text + "'")) {
        equations.emplace_back(std::move(name), std::move(*expression));
      }
    }
    for (const std::string& name : new_names) {
      if (table->get(name) == nullptr) {
        report(*table, subject + " has no equation for " + shown(name));
      }
    }
    return equations;
  }

  void read_substitution_steps(const toml::node* node, const std::optional<Frame>& last) {
    UniqueNames ids("step id");
    UniqueNames defined("definition of coordinate");
    for (const toml::table* table : read_table_array(node, "steps")) {
      SubstitutionStep step;
      step.position = position_of(*table);
      TableReader reader(problems_, *table, step.position, "in [[steps]]", "this step",
                         {"id", "equation", "defines", "expanded", "text"});
      read_step_id(reader, step.id, ids, "step");
      if (auto equation = read_string(reader.required("equation"), "'equation'")) {
        step.equation = *equation;
      }
      if (auto defines = read_name(reader.required("defines"), "'defines'")) {
        if (last && std::find(last->begin(), last->end(), defines->text) == last->end()) {
          problems_.add(defines->position,
                        "'defines' must be a coordinate of the last rotation's 'to' (" +
                            joined(*last) + "), not " + shown(defines->text));
        } else {
          defined.add(*defines, problems_);
        }
        step.defines = std::move(*defines);
      }
      if (auto expanded = read_expression(reader.required("expanded"), "'expanded'")) {
        step.expanded = std::move(*expanded);
      }
      if (auto text = read_string(reader.optional("text"), "'text'")) step.text = *text;
      reader.report_unknown_keys();
      derivation_.substitution_steps.push_back(std::move(step));
    }
  }

  SourceText source_;
  const std::string& name_;
  const LoadLimits& limits_;
  Problems problems_;
  Derivation derivation_;

  std::set<std::string, std::less<>> angle_names_;
  // spherical: every point of [points], and those read so far, in file order
  std::set<std::string, std::less<>> all_points_;
  std::vector<std::string> defined_points_;
  std::set<std::string, std::less<>> defined_point_set_;
  bool points_known_ = false;
  // matrix-product
  std::set<std::string, std::less<>> matrix_names_;
  std::set<std::string, std::less<>> all_products_;
  std::vector<std::string> defined_products_;
  std::set<std::string, std::less<>> defined_product_set_;
  bool products_known_ = false;
  // substitution: the coordinates of every frame so far
  std::set<std::string, std::less<>> used_coordinates_;
};

// ---------------------------------------------------------------- files

[[noreturn]] void fail_file(const std::string& path, const std::string& message) {
  throw LoadError({error_at(path, SourcePosition{1, 1}, message)});
}

std::string too_big(std::uintmax_t size, std::size_t limit) {
  return "the file is " + std::to_string(size) + " bytes, over the limit of " +
         std::to_string(limit) + " bytes (raise it with --max-file-bytes)";
}

std::string not_regular(mode_t mode) {
  std::string kind = "not a regular file";
  if (S_ISDIR(mode)) return "this is a directory, not a derivation file";
  if (S_ISFIFO(mode)) kind = "a FIFO";
  if (S_ISCHR(mode)) kind = "a character device";
  if (S_ISBLK(mode)) kind = "a block device";
  if (S_ISSOCK(mode)) kind = "a socket";
  return "this is " + kind + ", not a regular file; derivations are read from regular files only";
}

std::string system_error(const std::string& what) { return what + ": " + std::strerror(errno); }

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() { ::close(fd_); }
  [[nodiscard]] int get() const { return fd_; }

 private:
  int fd_;
};

// The whole file, if it is a readable regular file of at most `max_bytes`.
// Checks the type before opening (opening a FIFO blocks) and opens without
// blocking in case the path is replaced by one in between.
std::string read_regular_file(const std::string& path, std::size_t max_bytes) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) fail_file(path, system_error("cannot read the file"));
  if (!S_ISREG(info.st_mode)) fail_file(path, not_regular(info.st_mode));
  if (static_cast<std::uintmax_t>(info.st_size) > max_bytes) {
    fail_file(path, too_big(static_cast<std::uintmax_t>(info.st_size), max_bytes));
  }
  const FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) fail_file(path, system_error("cannot open the file"));
  if (::fstat(fd.get(), &info) != 0) fail_file(path, system_error("cannot read the file"));
  if (!S_ISREG(info.st_mode)) fail_file(path, not_regular(info.st_mode));

  std::string text;
  std::array<char, 1 << 16> buffer{};
  for (;;) {
    const ssize_t count = ::read(fd.get(), buffer.data(), buffer.size());
    if (count < 0 && errno == EINTR) continue;
    if (count < 0) fail_file(path, system_error("cannot read the file"));
    if (count == 0) break;
    const auto bytes = static_cast<std::size_t>(count);
    if (text.size() + bytes > max_bytes) fail_file(path, too_big(text.size() + bytes, max_bytes));
    text.append(buffer.data(), bytes);
  }
  return text;
}

std::string joined_lines(const std::vector<diag::Diagnostic>& diagnostics) {
  std::string out;
  for (const diag::Diagnostic& d : diagnostics)
    out += (out.empty() ? "" : "\n") + diag::text_line(d);
  return out;
}

}  // namespace

LoadError::LoadError(std::vector<diag::Diagnostic> diagnostics)
    : std::runtime_error(joined_lines(diagnostics)), diagnostics_(std::move(diagnostics)) {}

std::vector<std::string> LoadError::lines() const {
  std::vector<std::string> lines;
  for (const diag::Diagnostic& d : diagnostics_) lines.push_back(diag::text_line(d));
  return lines;
}

Derivation load_text(std::string_view text, const std::string& name, const LoadLimits& limits) {
  if (text.size() > limits.max_file_bytes)
    fail_file(name, too_big(text.size(), limits.max_file_bytes));
  return Loader(text, name, limits).load();
}

Derivation load_file(const std::string& path, const LoadLimits& limits) {
  const std::string text = read_regular_file(path, limits.max_file_bytes);
  return load_text(text, path, limits);
}

std::vector<std::string> derivation_files(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_directory(path, error)) return {path};
  std::filesystem::directory_iterator entry(path, error);
  if (error) fail_file(path, "cannot read the directory: " + error.message());
  const std::string prefix = path.ends_with('/') ? path : path + "/";
  std::vector<std::string> files;
  for (; entry != std::filesystem::directory_iterator(); entry.increment(error)) {
    if (error) fail_file(path, "cannot read the directory: " + error.message());
    const std::string name = entry->path().filename().string();
    if (name.starts_with('.') || !name.ends_with(".toml")) continue;
    std::error_code type_error;
    if (entry->is_directory(type_error)) continue;
    files.push_back(prefix + name);
  }
  if (error) fail_file(path, "cannot read the directory: " + error.message());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace dc::derivation

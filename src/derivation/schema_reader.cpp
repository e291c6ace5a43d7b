#include "derivation/schema_reader.hpp"

#include <algorithm>
#include <set>

#include "derivation/messages.hpp"
#include "expr/parser.hpp"

namespace dc::derivation::detail {
namespace {

bool is_identifier(std::string_view name) {
  const auto letter = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
  };
  if (name.empty() || !letter(name[0])) return false;
  return std::all_of(name.begin(), name.end(),
                     [&](char c) { return letter(c) || (c >= '0' && c <= '9'); });
}

}  // namespace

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

const toml::node* TableReader::required(std::string_view key) const {
  const toml::node* node = table_.get(key);
  if (node == nullptr) problems_.add(position_, subject_ + " has no " + key_phrase(key));
  return node;
}

SourcePosition TableReader::key_position(std::string_view key) const {
  const auto it = table_.find(key);
  return it == table_.end() ? position_ : position_of(it->first);
}

void TableReader::report_unknown_keys() const {
  for (const auto& [key, node] : table_) {
    if (std::find(keys_.begin(), keys_.end(), key.str()) != keys_.end()) continue;
    problems_.add(position_of(key), "unknown key " + shown(key.str()) + " " + where_ +
                                        "; expected one of: " + expected_keys());
  }
}

std::string TableReader::expected_keys() const {
  std::string out;
  for (const auto key : keys_) out += (out.empty() ? "" : ", ") + std::string(key);
  return out;
}

void UniqueNames::add(const Name& name, Problems& problems) {
  const auto [it, inserted] = first_use_.emplace(name.text, name.position);
  if (!inserted) {
    problems.add(name.position, "duplicate " + kind_ + " " + shown(name.text) + " (first at line " +
                                    std::to_string(it->second.line) + ")");
  }
}

void SchemaReader::report(const toml::node& node, std::string message) const {
  problems_.add(position_of(node), std::move(message));
}

std::optional<std::string> SchemaReader::read_string(const toml::node* node,
                                                     const std::string& what) const {
  if (node == nullptr) return std::nullopt;
  if (const auto* string = node->as_string()) return string->get();
  report(*node, what + " must be a string, not " + type_phrase(node->type()));
  return std::nullopt;
}

std::optional<Name> SchemaReader::read_name(const toml::node* node, const std::string& what) const {
  auto text = read_string(node, what);
  if (!text) return std::nullopt;
  return Name{std::move(*text), position_of(*node)};
}

std::optional<std::int64_t> SchemaReader::read_integer(const toml::node* node,
                                                       const std::string& what) const {
  if (node == nullptr) return std::nullopt;
  if (const auto* integer = node->as_integer()) return integer->get();
  report(*node, what + " must be an integer, not " + type_phrase(node->type()));
  return std::nullopt;
}

const toml::array* SchemaReader::read_array(const toml::node* node, const std::string& what) const {
  if (node == nullptr) return nullptr;
  if (const auto* array = node->as_array()) return array;
  report(*node, what + " must be an array, not " + type_phrase(node->type()));
  return nullptr;
}

const toml::table* SchemaReader::read_table(const toml::node* node, const std::string& what) const {
  if (node == nullptr) return nullptr;
  if (const auto* table = node->as_table()) return table;
  report(*node, what + " must be a table, not " + type_phrase(node->type()));
  return nullptr;
}

std::optional<Expression> SchemaReader::read_expression(const toml::node* node,
                                                        const std::string& what) const {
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
    expr::Parsed parsed = expr::parse_written(text, symbols_, expressions_, origin);
    return Expression{text, std::move(parsed.value), origin, std::move(parsed.syntax)};
  } catch (const expr::SourceError& error) {
    problems_.add(error.position(), error.what());
    return std::nullopt;
  }
}

// Why the string `text` at `quote` is not a single-line literal string, as
// the raw file shows it; positions inside the string are exact only then.
std::optional<std::string> SchemaReader::literal_string_problem(SourcePosition quote,
                                                                const std::string& text,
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

std::optional<std::vector<Name>> SchemaReader::read_names(const toml::node* node,
                                                          const std::string& what) const {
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

bool SchemaReader::has_count(const toml::node& node, const std::vector<Name>& names,
                             std::size_t count, const std::string& what,
                             const std::string& noun) const {
  if (names.size() == count) return true;
  report(node, what + " must name " + std::to_string(count) + " " + noun + ", not " +
                   std::to_string(names.size()));
  return false;
}

bool SchemaReader::all_distinct(const std::vector<Name>& names, const std::string& what) const {
  bool distinct = true;
  std::set<std::string_view> seen;
  for (const Name& name : names) {
    if (seen.insert(name.text).second) continue;
    problems_.add(name.position, what + " names " + shown(name.text) + " twice");
    distinct = false;
  }
  return distinct;
}

std::optional<char> SchemaReader::read_axis(const toml::node* node) const {
  auto name = read_name(node, "'axis'");
  if (!name) return std::nullopt;
  if (name->text == "x" || name->text == "y" || name->text == "z") return name->text[0];
  problems_.add(name->position, "'axis' must be \"x\", \"y\" or \"z\", not " + shown(name->text));
  return std::nullopt;
}

std::vector<const toml::table*> SchemaReader::read_table_array(const toml::node* node,
                                                               std::string_view key) const {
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

void SchemaReader::read_step_id(TableReader& reader, Name& id, UniqueNames& ids,
                                const std::string& kind) const {
  auto name = read_name(reader.required("id"), "'id'");
  if (!name) return;
  ids.add(*name, problems_);
  reader.set_subject(kind + " " + shown(name->text));
  id = std::move(*name);
}

}  // namespace dc::derivation::detail

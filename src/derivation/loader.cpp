// The loader's entry: the text checked and parsed (source_text), the common
// keys read, then the keys of the file's method, dispatched by the table of
// methods below; every schema problem is collected and thrown together.

#include "derivation/loader.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <toml++/toml.h>

#include "derivation/common_keys.hpp"
#include "derivation/file_reading.hpp"
#include "derivation/messages.hpp"
#include "derivation/method_reader.hpp"
#include "derivation/problems.hpp"
#include "derivation/schema_reader.hpp"
#include "derivation/source_text.hpp"

namespace dc::derivation {
namespace {

using namespace detail;

// Every method, in the order the message for an unknown one names them. A
// new method is one new file with its MethodReader and one line here.
constexpr std::array<const MethodReader*, 3> method_readers{&spherical_reader, &substitution_reader,
                                                            &matrix_product_reader};

constexpr std::array<std::string_view, 7> common_keys{"format", "title",     "source", "method",
                                                      "note",   "reference", "angles"};

// With no known method, a key of any method is allowed. Listed as the
// messages have always listed them ('derives' thrice), then the keys of
// methods added since.
std::vector<std::string_view> keys_of_any_method() {
  std::vector<std::string_view> keys{common_keys.begin(), common_keys.end()};
  keys.insert(keys.end(), {"axes", "points", "steps", "derives", "rotation-matrix", "matrices",
                           "products", "derives", "coordinates", "rotations", "derives"});
  for (const MethodReader* method : method_readers) {
    for (const std::string_view key : method->keys) {
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
    }
  }
  return keys;
}

std::vector<std::string_view> top_level_keys(const MethodReader* method) {
  if (method == nullptr) return keys_of_any_method();
  std::vector<std::string_view> keys{common_keys.begin(), common_keys.end()};
  keys.insert(keys.end(), method->keys.begin(), method->keys.end());
  return keys;
}

// The reader of the file's method, or nullptr (reported) if it has none.
const MethodReader* read_method(LoadContext& context, const toml::node* node) {
  auto name = context.schema.read_name(node, "'method'");
  if (!name) return nullptr;
  for (const MethodReader* method : method_readers) {
    if (name->text != to_string(method->method)) continue;
    context.derivation.method = method->method;
    context.derivation.method_position = name->position;
    return method;
  }
  std::vector<std::string_view> names;
  for (const MethodReader* method : method_readers) names.emplace_back(to_string(method->method));
  context.schema.problems().add(
      name->position, "unknown method " + shown(name->text) + " (methods: " + joined(names) + ")");
  return nullptr;
}

// Symbols are declared before any expression is parsed: the angles, then
// the method's own (substitution's coordinates), each in file order.
void read_document(LoadContext& context, const toml::table& root) {
  const MethodReader* method = read_method(context, root.get("method"));
  TableReader top(context.schema.problems(), root, SourcePosition{1, 1},
                  method != nullptr ? "at the top level of a " +
                                          std::string(to_string(method->method)) + " derivation"
                                    : std::string("at the top level"),
                  "the file", top_level_keys(method));
  read_header(context, top);
  declare_angles(context, root);
  if (method != nullptr && method->declare_symbols != nullptr) {
    method->declare_symbols(context, root);
  }
  read_angles(context, top.required("angles"));
  read_reference(context, top.optional("reference"));
  if (method != nullptr) method->read(context, top);
  top.report_unknown_keys();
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
  const SourceText source(text);
  auto parsed = parse_document(source);
  if (const auto* problem = std::get_if<Problem>(&parsed)) {
    throw LoadError({error_at(name, problem->position, problem->message)});
  }
  Problems problems;
  Derivation derivation;
  derivation.symbols = std::make_shared<expr::SymbolTable>(false);
  LoadContext context{
      SchemaReader(problems, source, *derivation.symbols, limits.expressions), derivation, {}};
  read_document(context, std::get<toml::table>(parsed));
  if (!problems.empty()) throw LoadError(problems.diagnostics(name, limits.max_errors));
  derivation.file = name;
  return derivation;
}

Derivation load_file(const std::string& path, const LoadLimits& limits) {
  const std::string text = read_regular_file(path, limits.max_file_bytes);
  return load_text(text, path, limits);
}

}  // namespace dc::derivation

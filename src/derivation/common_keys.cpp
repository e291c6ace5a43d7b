#include "derivation/common_keys.hpp"

#include <algorithm>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "derivation/messages.hpp"

namespace dc::derivation::detail {
namespace {

// Reads the common keys into the context's Derivation.
class CommonKeysReader : SchemaReader {
 public:
  explicit CommonKeysReader(LoadContext& context)
      : SchemaReader(context.schema),
        problems_(context.schema.problems()),
        derivation_(context.derivation),
        angle_names_(context.angle_names) {}

  void read_header(const TableReader& top) {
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
  }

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

 private:
  Problems& problems_;
  Derivation& derivation_;
  std::set<std::string, std::less<>>& angle_names_;
};

}  // namespace

void read_header(LoadContext& context, const TableReader& top) {
  CommonKeysReader(context).read_header(top);
}

void declare_angles(LoadContext& context, const toml::table& root) {
  CommonKeysReader(context).declare_angles(root);
}

void read_angles(LoadContext& context, const toml::node* node) {
  CommonKeysReader(context).read_angles(node);
}

void read_reference(LoadContext& context, const toml::node* node) {
  CommonKeysReader(context).read_reference(node);
}

void read_derives(LoadContext& context, const toml::node* node) {
  CommonKeysReader(context).read_derives(node);
}

}  // namespace dc::derivation::detail

// The keys of the substitution method (docs/derivation-format.md): the
// 'coordinates', [[rotations]] that each name two new coordinates by the
// equations of a plane rotation, and [[steps]] that each expand one
// coordinate of the last frame.

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "derivation/messages.hpp"
#include "derivation/method_reader.hpp"

namespace dc::derivation::detail {
namespace {

int axis_index(char axis) { return axis - 'x'; }

class SubstitutionReader : SchemaReader {
 public:
  using Frame = std::array<std::string, 3>;

  explicit SubstitutionReader(LoadContext& context)
      : SchemaReader(context.schema),
        problems_(context.schema.problems()),
        derivation_(context.derivation),
        angle_names_(context.angle_names) {}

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

  void read(const TableReader& top) {
    std::optional<Frame> frame = read_coordinates(top.required("coordinates"));
    frame = read_rotations(top.required("rotations"), std::move(frame));
    read_substitution_steps(top.required("steps"), frame);
  }

 private:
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

  Problems& problems_;
  Derivation& derivation_;
  const std::set<std::string, std::less<>>& angle_names_;
  // the coordinates of every frame so far
  std::set<std::string, std::less<>> used_coordinates_;
};

void declare_coordinates(LoadContext& context, const toml::table& root) {
  SubstitutionReader(context).declare_coordinates(root);
}

void read_substitution(LoadContext& context, const TableReader& top) {
  SubstitutionReader(context).read(top);
}

constexpr std::array<std::string_view, 3> substitution_keys{"coordinates", "rotations", "steps"};

}  // namespace

const MethodReader substitution_reader{Method::substitution, substitution_keys, declare_coordinates,
                                       read_substitution};

}  // namespace dc::derivation::detail

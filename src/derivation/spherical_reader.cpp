// The keys of the spherical method (docs/derivation-format.md): [points]
// built from the axes by rotations, [axes], and [[steps]] that each derive
// one entry of the rotation matrix by a rule applied to a spherical
// triangle, with the [[steps.claims]] the rule rests on.

#include <algorithm>
#include <array>
#include <climits>
#include <cstdint>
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

class SphericalReader : SchemaReader {
 public:
  explicit SphericalReader(LoadContext& context)
      : SchemaReader(context.schema),
        problems_(context.schema.problems()),
        derivation_(context.derivation) {}

  void read(const TableReader& top) {
    read_points(top.required("points"));
    read_axes(top.required("axes"));
    read_spherical_steps(top.required("steps"));
  }

 private:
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

  Problems& problems_;
  Derivation& derivation_;
  // every point of [points], and those read so far, in file order
  std::set<std::string, std::less<>> all_points_;
  std::vector<std::string> defined_points_;
  std::set<std::string, std::less<>> defined_point_set_;
  bool points_known_ = false;
};

void read_spherical(LoadContext& context, const TableReader& top) {
  read_derives(context, top.optional("derives"));
  SphericalReader(context).read(top);
}

constexpr std::array<std::string_view, 4> spherical_keys{"axes", "points", "steps", "derives"};

}  // namespace

const MethodReader spherical_reader{Method::spherical, spherical_keys, nullptr, read_spherical};

}  // namespace dc::derivation::detail

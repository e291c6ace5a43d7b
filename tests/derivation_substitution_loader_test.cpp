// The substitution method's keys: the coordinates, rotations that chain
// their frames, their equations, the steps.

#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "derivation/loader.hpp"
#include "support/derivation_loading.hpp"

namespace dc::derivation {
namespace {

using namespace loader_test;
using ::testing::ElementsAre;

TEST(DerivationSubstitutionLoader, LoadsASubstitutionFileWithSymbolsInFileOrder) {
  const Derivation d = load_text(substitution_file, "s.toml");
  EXPECT_EQ(d.method, Method::substitution);
  EXPECT_EQ(d.coordinates[2].text, "zs");
  EXPECT_EQ(d.coordinates[2].position, position(5, 28));
  // Angles first (omega before phi although 'phi' sorts first), then
  // coordinates as they appear.
  std::vector<std::string> symbols;
  for (const auto& s : d.symbols->symbols()) symbols.push_back(s.get_name());
  EXPECT_THAT(symbols, ElementsAre("omega", "phi", "xs", "ys", "zs", "y1", "z1", "x", "z"));
  ASSERT_EQ(d.angles.size(), 2u);
  EXPECT_EQ(d.angles[0].name.text, "omega");

  ASSERT_EQ(d.rotations.size(), 2u);
  const PlaneRotation& first = d.rotations[0];
  EXPECT_EQ(first.id.text, "omega");
  EXPECT_EQ(first.position, position(15, 1));
  EXPECT_EQ(first.axis, 'x');
  EXPECT_EQ(first.from[1].text, "ys");
  EXPECT_EQ(first.to[2].text, "z1");
  EXPECT_EQ(first.text, "first");
  ASSERT_EQ(first.equations.size(), 2u);
  EXPECT_EQ(first.equations[0].first.text, "z1");  // file order
  EXPECT_EQ(first.equations[0].first.position, position(21, 11));
  EXPECT_EQ(first.equations[0].second.position, position(21, 17));
  EXPECT_EQ(first.equations[1].first.text, "y1");
  const PlaneRotation& second = d.rotations[1];
  EXPECT_EQ(second.axis, 'y');
  ASSERT_EQ(second.equations.size(), 2u);
  EXPECT_EQ(second.equations[0].first.text, "x");
  EXPECT_EQ(second.equations[1].second.text, "xs*sin(phi) + z1*cos(phi)");

  ASSERT_EQ(d.substitution_steps.size(), 1u);
  const SubstitutionStep& step = d.substitution_steps[0];
  EXPECT_EQ(step.id.text, "x");
  EXPECT_EQ(step.defines.text, "x");
  EXPECT_EQ(step.expanded.position, position(37, 13));
  EXPECT_EQ(step.text, "words");
  EXPECT_EQ(step.position, position(33, 1));
}

TEST(DerivationSubstitutionLoader, CoordinatesAreThreeDistinctNewIdentifiers) {
  const std::string_view s = substitution_file;
  EXPECT_EQ(error_of(replaced(s, "coordinates = [\"xs\", \"ys\", \"zs\"]",
                              "coordinates = [\"xs\", \"ys\", \"zs\", \"ws\"]")),
            err("5:15", "'coordinates' must name 3 coordinates, not 4"));
  const auto clash = errors_of(replaced(s, "coordinates = [\"xs\", \"ys\", \"zs\"]",
                                        "coordinates = [\"xs\", \"ys\", \"phi\"]"));
  ASSERT_FALSE(clash.empty());
  EXPECT_EQ(clash[0], err("5:28", "coordinate 'phi' is also the name of an angle"));
  const auto reserved = errors_of(replaced(s, "coordinates = [\"xs\", \"ys\", \"zs\"]",
                                           "coordinates = [\"xs\", \"ys\", \"sin\"]"));
  ASSERT_FALSE(reserved.empty());
  EXPECT_EQ(reserved[0], err("5:28",
                             "coordinate 'sin' is reserved in expressions (sin, cos, tan, "
                             "sqrt, pi, deg)"));
}

TEST(DerivationSubstitutionLoader, RotationsChainTheirFrames) {
  const std::string_view s = substitution_file;
  EXPECT_EQ(
      error_of(replaced(s, "from = [\"xs\", \"ys\", \"zs\"]", "from = [\"xs\", \"zs\", \"ys\"]")),
      err("19:8", "'from' of the first rotation must be the 'coordinates' [xs, ys, zs]"));
  EXPECT_EQ(
      error_of(replaced(s, "from = [\"xs\", \"y1\", \"z1\"]", "from = [\"xs\", \"y1\", \"zs\"]")),
      err("29:8", "'from' must be the previous rotation's 'to' [xs, y1, z1]"));
  EXPECT_THAT(
      errors_of(replaced(s, "to = [\"xs\", \"y1\", \"z1\"]", "to = [\"x1\", \"y1\", \"z1\"]")),
      ElementsAre(err("20:7",
                      "the coordinate along the x axis keeps its name: the first "
                      "entry of 'to' must be 'xs', not 'x1'"),
                  err("29:8", "'from' must be the previous rotation's 'to' [x1, y1, z1]")));
  EXPECT_THAT(errors_of(replaced(s, "to = [\"x\", \"y1\", \"z\"]", "to = [\"x\", \"y1\", \"zs\"]")),
              ElementsAre(err("30:18",
                              "coordinate 'zs' is not new; a rotation names two new "
                              "coordinates besides the one along its axis"),
                          err("31:48",
                              "unknown key 'z' in 'equations'; expected the new "
                              "coordinates of this rotation: x")));
  EXPECT_EQ(error_of(replaced(s, "id = \"phi\"\naxis = \"y\"\n", "id = \"phi\"\n")),
            err("25:1", "rotation 'phi' has no 'axis'"));
}

TEST(DerivationSubstitutionLoader, EquationsDefineExactlyTheNewCoordinates) {
  const std::string_view s = substitution_file;
  EXPECT_THAT(errors_of(replaced(s, "equations.z1 =", "equations.w1 =")),
              ElementsAre(err("21:1", "rotation 'omega' has no equation for 'z1'"),
                          err("21:11",
                              "unknown key 'w1' in 'equations'; expected the new "
                              "coordinates of this rotation: y1, z1")));
  EXPECT_THAT(
      errors_of(replaced(s, "equations = { x = ", "equations = { x = 1, z = 2 }\nq = { x = ")),
      ElementsAre(err("31:19",
                      "'equations.x' must be an expression in a literal string ('...'), "
                      "not an integer"),
                  err("31:26",
                      "'equations.z' must be an expression in a literal string ('...'), "
                      "not an integer"),
                  err("32:1",
                      "unknown key 'q' in [[rotations]]; expected one of: id, axis, angle, "
                      "from, to, equations, text")));
}

TEST(DerivationSubstitutionLoader, SubstitutionStepsDefineCoordinatesOfTheLastFrame) {
  const std::string_view s = substitution_file;
  EXPECT_EQ(error_of(replaced(s, "defines = \"x\"", "defines = \"y\"")),
            err("36:11",
                "'defines' must be a coordinate of the last rotation's 'to' (x, y1, z), "
                "not 'y'"));
  const std::string twice =
      std::string(s) +
      "\n[[steps]]\nid = \"x2\"\nequation = \"(21)\"\ndefines = \"x\"\nexpanded = 'xs'\n";
  EXPECT_EQ(error_of(twice), err(at(twice, "\"x\"\nexpanded = 'xs'"),
                                 "duplicate definition of coordinate 'x' (first at line 36)"));
  // Without them, 'ys' and 'zs' are unknown symbols too (xs is declared by 'to').
  const auto missing = errors_of(replaced(s, "coordinates = [\"xs\", \"ys\", \"zs\"]\n", ""));
  ASSERT_FALSE(missing.empty());
  EXPECT_EQ(missing[0], err("1:1", "the file has no 'coordinates'"));
}

}  // namespace
}  // namespace dc::derivation

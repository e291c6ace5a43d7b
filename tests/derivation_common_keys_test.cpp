// The keys of every derivation file: the header, the angles and their
// domains, the reference convention, and 'derives'.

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

TEST(DerivationCommonKeys, MissingTopLevelKeysAreReportedAtTheStart) {
  EXPECT_EQ(error_of(replaced(spherical_file, "title = \"Minimal spherical\"\n", "")),
            err("1:1", "the file has no 'title'"));
  // [axes] is optional; without it a target a_ij is the error, at the target.
  const std::string no_axes = replaced(spherical_file,
                                       "[axes]\nnew = [\"x\", \"y\", \"z\"]\nold = "
                                       "[\"x*\", \"y*\", \"z*\"]\n",
                                       "");
  EXPECT_EQ(error_of(no_axes),
            err(at(no_axes, "target = \"a12\"", 9),
                "target 'a12' is an entry of the rotation matrix, but the file has no [axes]; "
                "give a side or an angle: target = { side = [\"A\", \"B\"] }"));
}

TEST(DerivationCommonKeys, FormatMustBeTheInteger1) {
  EXPECT_EQ(error_of(replaced(spherical_file, "format = 1", "format = 2")),
            err("1:10", "unsupported format 2; this derivcheck reads format = 1"));
  EXPECT_EQ(error_of(replaced(spherical_file, "format = 1", "format = \"1\"")),
            err("1:10", "'format' must be an integer, not a string"));
}

TEST(DerivationCommonKeys, AngleNamesAreUnreservedIdentifiers) {
  const std::string reserved =
      replaced(spherical_file, "[axes]", "[angles.pi]\ntex = 'p'\ndomain = ['0', '1']\n\n[axes]");
  EXPECT_EQ(error_of(reserved),
            err("11:9", "angle 'pi' is reserved in expressions (sin, cos, tan, sqrt, pi, deg)"));
  const std::string greek = replaced(spherical_file, "[axes]",
                                     "[angles.\"ω\"]\ntex = 'w'\ndomain = ['0', '1']\n\n[axes]");
  EXPECT_EQ(error_of(greek),
            err("11:9",
                "angle 'ω' is not an identifier (ASCII letters, digits and '_', not "
                "starting with a digit); write 'omega'"));
}

TEST(DerivationCommonKeys, AnglesNeedTexAndATwoEntryDomain) {
  EXPECT_EQ(error_of(replaced(spherical_file, "tex = '\\varphi'\n", "")),
            err("7:1", "angle 'phi' has no 'tex'"));
  EXPECT_EQ(error_of(replaced(spherical_file, "domain = ['0deg', '90deg']", "domain = ['0deg']")),
            err("9:10", "'domain' must have 2 entries, the lower and the upper bound, not 1"));
  EXPECT_EQ(error_of(replaced(spherical_file, "domain = ['0deg', '90deg']", "domain = '0deg'")),
            err("9:10", "'domain' must be an array, not a string"));
  EXPECT_EQ(error_of(replaced(spherical_file, "domain = ['0deg', '90deg']",
                              "domain = ['0deg', '90deg']\nunit = 'deg'")),
            err("10:1", "unknown key 'unit' in [angles.phi]; expected one of: tex, domain"));
}

TEST(DerivationCommonKeys, AnglesAreDeclaredInFileOrder) {
  const std::string text =
      replaced(spherical_file, "[axes]",
               "[angles.kappa]\ntex = '\\kappa'\ndomain = ['0', '1']\n\n[angles.alpha]\ntex = "
               "'a'\ndomain = ['0', '1']\n\n[axes]");
  const Derivation d = load_text(text, "t.toml");
  std::vector<std::string> names;
  for (const auto& s : d.symbols->symbols()) names.push_back(s.get_name());
  EXPECT_THAT(names, ElementsAre("phi", "kappa", "alpha"));
  ASSERT_EQ(d.angles.size(), 3u);
  EXPECT_EQ(d.angles[1].name.text, "kappa");
  EXPECT_EQ(d.angles[1].tex, "\\kappa");
}

TEST(DerivationCommonKeys, ReadsTheReferenceConvention) {
  const std::string line =
      "reference = { sequence = \"zz\", convention = \"extrinsic\", angles = [\"phi\", \"phi\"] }";
  const std::string text = replaced(spherical_file, "note = \"a note\"", line);
  const Derivation d = load_text(text, "t.toml");
  ASSERT_TRUE(d.reference.has_value());
  EXPECT_EQ(d.reference->position, position(5, 13));  // the inline table's '{'
  EXPECT_EQ(d.reference->sequence.text, "zz");
  EXPECT_EQ(d.reference->sequence.position, position(5, 26));
  EXPECT_EQ(d.reference->convention.text, "extrinsic");
  ASSERT_EQ(d.reference->angles.size(), 2u);
  EXPECT_EQ(d.reference->angles[1].text, "phi");
  EXPECT_FALSE(load_text(spherical_file, "t.toml").reference.has_value());
}

TEST(DerivationCommonKeys, ReferenceConventionIsChecked) {
  const auto with = [](std::string_view reference) {
    return replaced(spherical_file, "note = \"a note\"", "reference = " + std::string(reference));
  };
  EXPECT_EQ(error_of(with("{ sequence = \"xw\", convention = \"intrinsic\", angles = [\"phi\"] }")),
            err("5:26", "'sequence' must be axis letters x, y and z, as in \"xyz\", not 'xw'"));
  EXPECT_EQ(error_of(with("{ sequence = \"z\", convention = \"active\", angles = [\"phi\"] }")),
            err("5:44", "'convention' must be \"intrinsic\" or \"extrinsic\", not 'active'"));
  EXPECT_EQ(
      error_of(with("{ sequence = \"z\", convention = \"intrinsic\", angles = [\"theta\"] }")),
      err("5:67", "unknown angle 'theta' (angles: phi)"));
  EXPECT_EQ(error_of(with("{ sequence = \"zy\", convention = \"intrinsic\", angles = [\"phi\"] }")),
            err("5:67", "'angles' must name one angle per letter of 'sequence' (2), not 1"));
  EXPECT_EQ(error_of(with("{ sequence = \"z\", angles = [\"phi\"] }")),
            err("5:13", "'reference' has no 'convention'"));
  EXPECT_EQ(error_of(with("\"xyz\"")), err("5:13", "'reference' must be a table, not a string"));
}

// derives = [...] declares the subset of the a_ij a file derives
// (docs/derivation-format.md); each value is checked where it stands.
TEST(DerivationCommonKeys, DerivesNamesDistinctEntriesOfTheMatrix) {
  const std::string declared = replaced(spherical_file, "method = \"spherical\"\n",
                                        "method = \"spherical\"\nderives = [\"a12\", \"a31\"]\n");
  const Derivation d = load_text(declared, "t.toml");
  ASSERT_TRUE(d.derives);
  ASSERT_EQ(d.derives->size(), 2u);
  EXPECT_EQ(d.derives->front().text, "a12");
  EXPECT_EQ(d.derives->front().position, position(5, 12));
  EXPECT_EQ(d.derives_position, position(5, 11));
  EXPECT_FALSE(load_text(spherical_file, "t.toml").derives);

  const auto with = [](std::string_view value) {
    return replaced(spherical_file, "method = \"spherical\"\n",
                    "method = \"spherical\"\nderives = " + std::string(value) + "\n");
  };
  EXPECT_EQ(error_of(with("[\"a12\", \"a41\"]")),
            err("5:19",
                "each entry of 'derives' must be an entry of the rotation matrix, a11 "
                "to a33, not 'a41'"));
  EXPECT_EQ(error_of(with("[\"a12\", \"a12\"]")), err("5:19", "'derives' names 'a12' twice"));
  EXPECT_EQ(error_of(with("[]")),
            err("5:11",
                "'derives' is empty; name the entries the file derives, e.g. derives = "
                "[\"a11\"], or leave it out to derive all nine"));
  EXPECT_EQ(error_of(with("\"a12\"")), err("5:11", "'derives' must be an array, not a string"));
  // A substitution derives coordinates, not entries: the key is unknown there.
  const std::string substitution =
      replaced(substitution_file, "format = 1\n", "format = 1\nderives = [\"a11\"]\n");
  EXPECT_NE(error_of(substitution).find("unknown key 'derives'"), std::string::npos)
      << error_of(substitution);
}

}  // namespace
}  // namespace dc::derivation

// The derivation loader: minimal files of each method, every schema error
// with its exact message and position, and hostile files (FIFOs, NUL bytes,
// truncation, deep nesting) that must be refused without a crash or a hang.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "derivation/loader.hpp"
#include "expr/parser.hpp"
#include "support/test_support.hpp"

namespace dc::derivation {
namespace {

using ::testing::ElementsAre;

constexpr std::string_view spherical_file = R"toml(format = 1
title = "Minimal spherical"
source = "Test source"
method = "spherical"
note = "a note"

[angles.phi]
tex = '\varphi'
domain = ['0deg', '90deg']

[axes]
new = ["x", "y", "z"]
old = ["x*", "y*", "z*"]

[points]
"x*" = { axis = "x" }
"y*" = { axis = "y" }
"z*" = { axis = "z" }
"x" = { rotate = "x*", about = "z*", angle = 'phi' }
"y" = { rotate = "y*", about = "z*", angle = 'phi', note = "turned" }
"z" = { axis = "z" }

[[steps]]
id = "a12"
equation = "(3)"
figure = 3
target = "a12"
arc = ["x", "y*"]
triangle = ["x", "y*", "x*"]
transcribed = "xy*x*"
rule = "arc-difference"
instance = 'cos(90deg - phi)'
result = 'sin(phi)'
text = "words"

[[steps.claims]]
arc = ["x*", "y*"]
value = '90deg'
why = "axes are orthogonal"

[[steps.claims]]
right-angle = ["x", "x*", "y*"]
why = "a right angle"

[[steps.claims]]
pole = "z*"
equator = ["x*", "y*", "x"]
why = "a pole"

[[steps.claims]]
angle = ["x", "z*", "x*"]
value = 'phi'
why = "the rotation"
)toml";

constexpr std::string_view matrix_product_file = R"toml(format = 1
title = "Minimal matrix product"
source = "Test source"
method = "matrix-product"
rotation-matrix = "R"

[angles.omega]
tex = '\omega'
domain = ['-90deg', '90deg']

[angles.phi]
tex = '\varphi'
domain = ['0', '1']

[matrices.omega]
axis = "x"
angle = 'omega'
entries = [['1', '0', '0'], ['0', 'cos(omega)', 'sin(omega)'], ['0', '-sin(omega)', 'cos(omega)']]

[matrices.phi]
axis = "y"
angle = 'phi'
entries = [['cos(phi)', '0', '-sin(phi)'], ['0', '1', '0'], ['sin(phi)', '0', 'cos(phi)']]

[[products]]
name = "P"
factors = ["phi", "omega"]

[[products]]
name = "R"
factors = ["P", "omega"]

[[steps]]
id = "p11"
equation = "(12)"
product = "P"
target = "p11"
instance = 'cos(phi)*1 + 0*0 + (-sin(phi))*0'
result = 'cos(phi)'
)toml";

constexpr std::string_view substitution_file = R"toml(format = 1
title = "Minimal substitution"
source = "Test source"
method = "substitution"
coordinates = ["xs", "ys", "zs"]

[angles.omega]
tex = '\omega'
domain = ['0deg', '90deg']

[angles.phi]
tex = '\varphi'
domain = ['0deg', '90deg']

[[rotations]]
id = "omega"
axis = "x"
angle = 'omega'
from = ["xs", "ys", "zs"]
to = ["xs", "y1", "z1"]
equations.z1 = '-ys*sin(omega) + zs*cos(omega)'
equations.y1 = 'ys*cos(omega) + zs*sin(omega)'
text = "first"

[[rotations]]
id = "phi"
axis = "y"
angle = 'phi'
from = ["xs", "y1", "z1"]
to = ["x", "y1", "z"]
equations = { x = 'xs*cos(phi) - z1*sin(phi)', z = 'xs*sin(phi) + z1*cos(phi)' }

[[steps]]
id = "x"
equation = "(20)"
defines = "x"
expanded = 'cos(phi)*xs - sin(phi)*(-ys*sin(omega) + zs*cos(omega))'
text = "words"
)toml";

// `text` with the first `from` replaced by `to` (which must be there).
std::string replaced(std::string_view text, std::string_view from, std::string_view to) {
  std::string result(text);
  const auto at = result.find(from);
  EXPECT_NE(at, std::string::npos) << "no '" << from << "' in the test file";
  if (at != std::string::npos) result.replace(at, from.size(), to);
  return result;
}

// "LINE:COL" of the first `marker` in `text` (+ `offset` code points),
// columns in code points.
std::string at(std::string_view text, std::string_view marker, std::size_t offset = 0) {
  const auto byte = text.find(marker);
  EXPECT_NE(byte, std::string::npos) << "no '" << marker << "' in the test file";
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < byte; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0u) != 0x80u) {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column + offset);
}

std::vector<std::string> errors_of(std::string_view text, const LoadLimits& limits = {}) {
  try {
    (void)load_text(text, "t.toml", limits);
  } catch (const LoadError& error) {
    return error.lines();
  }
  return {};
}

// The one error line of `text`.
std::string error_of(std::string_view text) {
  const auto lines = errors_of(text);
  EXPECT_EQ(lines.size(), 1u) << ::testing::PrintToString(lines);
  return lines.empty() ? "(no error)" : lines.front();
}

std::vector<std::string> file_errors_of(const std::string& path, const LoadLimits& limits = {}) {
  try {
    (void)load_file(path, limits);
  } catch (const LoadError& error) {
    return error.lines();
  }
  return {};
}

void write_file(const std::string& path, std::string_view content) {
  std::ofstream(path, std::ios::binary) << content;
}

std::string err(std::string_view position, std::string_view message) {
  return "t.toml:" + std::string(position) + ": error: " + std::string(message);
}

SourcePosition position(std::size_t line, std::size_t column) { return {line, column}; }

// ------------------------------------------------------------------ valid files

TEST(DerivationLoader, LoadsASphericalFileWithEveryFieldAndPosition) {
  const Derivation d = load_text(spherical_file, "some/dir/s.toml");
  EXPECT_EQ(d.file, "some/dir/s.toml");
  EXPECT_EQ(d.title, "Minimal spherical");
  EXPECT_EQ(d.source, "Test source");
  EXPECT_EQ(d.note, "a note");
  EXPECT_EQ(d.method, Method::spherical);
  EXPECT_EQ(d.method_position, position(4, 10));

  ASSERT_EQ(d.angles.size(), 1u);
  EXPECT_EQ(d.angles[0].name.text, "phi");
  EXPECT_EQ(d.angles[0].name.position, position(7, 9));
  EXPECT_EQ(d.angles[0].tex, "\\varphi");
  EXPECT_EQ(d.angles[0].lower.position, position(9, 12));
  EXPECT_TRUE(d.angles[0].lower.value.is_zero());
  EXPECT_EQ(d.angles[0].upper.text, "90deg");
  EXPECT_EQ(d.angles[0].upper.position, position(9, 20));
  EXPECT_TRUE(d.angles[0].upper.value.is_equal(GiNaC::Pi / 2));
  ASSERT_EQ(d.symbols->symbols().size(), 1u);
  EXPECT_EQ(d.symbols->tex_of(d.symbols->symbols()[0]), "\\varphi");
  EXPECT_FALSE(d.symbols->open());

  EXPECT_EQ(d.new_axes[1].text, "y");
  EXPECT_EQ(d.new_axes[1].position, position(12, 13));
  EXPECT_EQ(d.old_axes[2].text, "z*");

  ASSERT_EQ(d.points.size(), 6u);
  std::vector<std::string> labels;
  for (const Point& p : d.points) labels.push_back(p.name.text);
  EXPECT_THAT(labels, ElementsAre("x*", "y*", "z*", "x", "y", "z"));  // file order
  EXPECT_EQ(d.points[1].kind, Point::Kind::axis);
  EXPECT_EQ(d.points[1].axis, 'y');
  EXPECT_EQ(d.points[1].name.position, position(17, 1));
  const Point& y = d.points[4];
  EXPECT_EQ(y.kind, Point::Kind::rotated);
  EXPECT_EQ(y.rotate.text, "y*");
  EXPECT_EQ(y.rotate.position, position(20, 18));
  EXPECT_EQ(y.about.text, "z*");
  ASSERT_TRUE(y.angle.has_value());
  EXPECT_EQ(y.angle->position, position(20, 47));
  EXPECT_EQ(y.note, "turned");

  ASSERT_EQ(d.spherical_steps.size(), 1u);
  const SphericalStep& step = d.spherical_steps[0];
  EXPECT_EQ(step.position, position(23, 1));  // the [[steps]] header
  EXPECT_EQ(step.id.text, "a12");
  EXPECT_EQ(step.id.position, position(24, 6));
  EXPECT_EQ(step.equation, "(3)");
  EXPECT_EQ(step.figure, 3);
  EXPECT_EQ(step.target.text, "a12");
  EXPECT_EQ(step.arc[0].text, "x");
  EXPECT_EQ(step.arc[1].text, "y*");
  ASSERT_EQ(step.triangle.size(), 3u);
  EXPECT_EQ(step.triangle[2].text, "x*");
  EXPECT_EQ(step.transcribed, "xy*x*");
  EXPECT_EQ(step.rule.text, "arc-difference");
  EXPECT_EQ(step.instance.text, "cos(90deg - phi)");
  EXPECT_EQ(step.instance.position, position(32, 13));  // just after the quote
  EXPECT_TRUE(step.instance.value.is_equal(
      expr::parse_expression("cos(90deg - phi)", *d.symbols, {}, position(32, 13))));
  EXPECT_EQ(step.result.position, position(33, 11));
  EXPECT_TRUE(step.result.value.is_equal(GiNaC::sin(d.symbols->symbols()[0])));
  EXPECT_EQ(step.text, "words");

  ASSERT_EQ(step.claims.size(), 4u);
  const Claim& arc = step.claims[0];
  EXPECT_EQ(arc.kind, Claim::Kind::arc);
  EXPECT_EQ(arc.position, position(36, 1));  // the [[steps.claims]] header
  ASSERT_EQ(arc.points.size(), 2u);
  EXPECT_EQ(arc.points[0].text, "x*");
  EXPECT_EQ(arc.points[0].position, position(37, 8));
  ASSERT_TRUE(arc.value.has_value());
  EXPECT_TRUE(arc.value->value.is_equal(GiNaC::Pi / 2));
  EXPECT_EQ(arc.why, "axes are orthogonal");
  EXPECT_EQ(step.claims[1].kind, Claim::Kind::right_angle);
  EXPECT_EQ(step.claims[1].points.size(), 3u);
  EXPECT_FALSE(step.claims[1].value.has_value());
  EXPECT_EQ(step.claims[2].kind, Claim::Kind::pole);
  std::vector<std::string> pole;
  for (const Name& n : step.claims[2].points) pole.push_back(n.text);
  EXPECT_THAT(pole, ElementsAre("z*", "x*", "y*", "x"));
  EXPECT_EQ(step.claims[3].kind, Claim::Kind::angle);
  EXPECT_EQ(step.claims[3].points[1].text, "z*");
  EXPECT_EQ(step.claims[3].value->text, "phi");
}

TEST(DerivationLoader, LoadsAMatrixProductFile) {
  const Derivation d = load_text(matrix_product_file, "m.toml");
  EXPECT_EQ(d.method, Method::matrix_product);
  EXPECT_EQ(d.rotation_matrix.text, "R");
  EXPECT_EQ(d.rotation_matrix.position, position(5, 19));
  ASSERT_EQ(d.matrices.size(), 2u);
  EXPECT_EQ(d.matrices[0].name.text, "omega");  // file order, not sorted
  EXPECT_EQ(d.matrices[0].position, position(15, 1));
  EXPECT_EQ(d.matrices[0].axis, 'x');
  EXPECT_EQ(d.matrices[1].name.text, "phi");
  EXPECT_EQ(d.matrices[1].axis, 'y');
  const Expression& entry = d.matrices[0].entries[1][2];
  EXPECT_EQ(entry.text, "sin(omega)");
  EXPECT_EQ(entry.position, position(18, 50));
  ASSERT_EQ(d.products.size(), 2u);
  EXPECT_EQ(d.products[1].name.text, "R");
  EXPECT_EQ(d.products[1].position, position(29, 1));
  ASSERT_EQ(d.products[1].factors.size(), 2u);
  EXPECT_EQ(d.products[1].factors[0].text, "P");
  ASSERT_EQ(d.product_steps.size(), 1u);
  const ProductStep& step = d.product_steps[0];
  EXPECT_EQ(step.id.text, "p11");
  EXPECT_EQ(step.equation, "(12)");
  EXPECT_EQ(step.product.text, "P");
  EXPECT_EQ(step.target.text, "p11");
  EXPECT_EQ(step.position, position(33, 1));
  EXPECT_EQ(step.result.position, position(39, 11));
  EXPECT_EQ(std::string(to_string(d.method)), "matrix-product");
}

TEST(DerivationLoader, LoadsASubstitutionFileWithSymbolsInFileOrder) {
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

TEST(DerivationLoader, ToStringNamesEachMethod) {
  EXPECT_STREQ(to_string(Method::spherical), "spherical");
  EXPECT_STREQ(to_string(Method::substitution), "substitution");
  EXPECT_STREQ(to_string(Method::matrix_product), "matrix-product");
}

TEST(DerivationLoader, StringsWithBracketsDotsAndQuotesAreNotNesting) {
  std::string text(spherical_file);
  text = replaced(text, "title = \"Minimal spherical\"",
                  "title = \"a.b.c.d.e.f.g.h.i.j.k.l.m.n.o.p.q.r [[[[{{{{ \\\" # \"");
  text = replaced(text, "note = \"a note\"",
                  "note = \"\"\"\n[[[[ a.b.c.d.e.f.g.h.i.j.k.l.m.n.o.p.q.r \\\"\"\" \"\"\"\"");
  const Derivation d = load_text(text, "t.toml");
  EXPECT_EQ(d.note, "[[[[ a.b.c.d.e.f.g.h.i.j.k.l.m.n.o.p.q.r \"\"\" \"");
}

// ------------------------------------------------------------------ TOML syntax

TEST(DerivationLoader, TomlSyntaxErrorsArePositioned) {
  EXPECT_EQ(error_of("format = 1\ntitle = \"x\" y\n"),
            err("2:13",
                "Error while parsing key-value pair: expected a comment or whitespace, "
                "saw 'y'"));
}

TEST(DerivationLoader, ColumnsCountCodePointsAfterAGreekLetter) {
  // toml++ counts code points: the 'x' is column 13, byte 14.
  EXPECT_EQ(error_of("title = \"ω\" x\n"),
            err("1:13",
                "Error while parsing key-value pair: expected a comment or whitespace, "
                "saw 'x'"));
  // A character outside the BMP is one column too; a byte order mark is none.
  EXPECT_EQ(error_of("title = \"\xF0\x9F\x98\x80\" x\n"),
            err("1:13",
                "Error while parsing key-value pair: expected a comment or whitespace, "
                "saw 'x'"));
  EXPECT_EQ(error_of("\xEF\xBB\xBF" + replaced(spherical_file, "format = 1", "format = 2")),
            err("1:10", "unsupported format 2; this derivcheck reads format = 1"));
  // A schema error after Greek letters on the same line.
  const std::string point = replaced(spherical_file, "\"z\" = { axis = \"z\" }",
                                     "\"z\" = { axis = \"z\" }\n\"ωφ\" = { axis = \"w\" }");
  EXPECT_EQ(error_of(point), err("22:17", "'axis' must be \"x\", \"y\" or \"z\", not 'w'"));
  // An expression error after a Greek letter inside the expression.
  const std::string expression =
      replaced(spherical_file, "result = 'sin(phi)'", "result = 'sin(φ) + )'");
  EXPECT_EQ(error_of(expression), err("33:20", "expected an expression, found ')'"));
}

TEST(DerivationLoader, DuplicateKeysPointAtTheSecondKey) {
  EXPECT_EQ(error_of("a = 1\n  a   =   2\n"),
            err("2:3", "duplicate key 'a' (already defined as an integer)"));
  EXPECT_EQ(error_of("p = { a = 'x', a = 'y' }\n"),
            err("1:16", "duplicate key 'a' (already defined as a string)"));
  EXPECT_EQ(error_of("[t]\na = 1\n[t]\n"),
            err("3:1", "Error while parsing table header: cannot redefine existing table 't'"));
}

TEST(DerivationLoader, InvalidUtf8IsReportedAtTheBadByte) {
  EXPECT_EQ(error_of("title = 'ω\xff'\n"),
            err("1:11", "invalid UTF-8 byte 0xFF (derivation files are UTF-8)"));
  EXPECT_EQ(
      error_of("a = 1\n# \xce\n"),
      err("2:3", "invalid UTF-8 sequence starting with byte 0xCE (derivation files are UTF-8)"));
  EXPECT_EQ(
      error_of("a = '\xed\xa0\x80'\n"),  // a UTF-16 surrogate
      err("1:6", "invalid UTF-8 sequence starting with byte 0xED (derivation files are UTF-8)"));
}

TEST(DerivationLoader, NulBytesAreErrors) {
  using namespace std::string_literals;
  EXPECT_EQ(error_of("title = 'a\0b'\n"s),
            err("1:11",
                "Error while parsing literal string: control characters other than TAB "
                "(U+0009) are explicitly prohibited"));
  EXPECT_EQ(error_of("format = 1\n\0"s),
            err("2:1",
                "Error while parsing root table: expected keys, tables, whitespace or "
                "comments, saw '\\u0000'"));
}

TEST(DerivationLoader, EveryTruncationIsAnErrorNotACrash) {
  for (std::size_t length = 0; length < spherical_file.size(); ++length) {
    try {
      (void)load_text(spherical_file.substr(0, length), "t.toml");
    } catch (const LoadError& error) {
      EXPECT_FALSE(error.lines().empty());
      for (const std::string& line : error.lines()) {
        EXPECT_TRUE(line.starts_with("t.toml:")) << line;
        EXPECT_EQ(line.find('\n'), std::string::npos);
      }
    }
  }
}

TEST(DerivationLoader, DeepNestingIsRefusedBeforeTomlPlusPlusRecurses) {
  // 100k nested arrays: refused at the 65th bracket (column 5 + 64).
  const std::string arrays = "a = " + std::string(100000, '[') + std::string(100000, ']') + "\n";
  EXPECT_EQ(error_of(arrays), err("1:69", "arrays and inline tables nested deeper than 64 levels"));
  // toml++ itself overflows the stack on about 40,000 levels of dotted keys.
  std::string dotted;
  for (int i = 0; i < 100000; ++i) dotted += "a.";
  EXPECT_EQ(error_of(dotted + "b = 1\n"), err("1:32", "a dotted key of more than 16 parts"));
  EXPECT_EQ(error_of("[" + dotted + "b]\n"), err("1:33", "a dotted key of more than 16 parts"));
  std::string tables = "a = ";
  for (int i = 0; i < 100000; ++i) tables += "{b=";
  EXPECT_EQ(error_of(tables),
            err("1:197", "arrays and inline tables nested deeper than 64 levels"));
}

// ------------------------------------------------------------------ top level

TEST(DerivationLoader, UnknownTopLevelKeysNameTheMethodsKeys) {
  const std::string text = replaced(spherical_file, "note = \"a note\"", "colour = 1");
  EXPECT_EQ(error_of(text),
            err("5:1",
                "unknown key 'colour' at the top level of a spherical derivation; "
                "expected one of: format, title, source, method, note, reference, angles, "
                "axes, points, steps, derives"));
}

TEST(DerivationLoader, MissingTopLevelKeysAreReportedAtTheStart) {
  EXPECT_EQ(error_of(replaced(spherical_file, "title = \"Minimal spherical\"\n", "")),
            err("1:1", "the file has no 'title'"));
  EXPECT_EQ(error_of(replaced(spherical_file,
                              "[axes]\nnew = [\"x\", \"y\", \"z\"]\nold = "
                              "[\"x*\", \"y*\", \"z*\"]\n",
                              "")),
            err("1:1", "the file has no 'axes'"));
}

TEST(DerivationLoader, FormatMustBeTheInteger1) {
  EXPECT_EQ(error_of(replaced(spherical_file, "format = 1", "format = 2")),
            err("1:10", "unsupported format 2; this derivcheck reads format = 1"));
  EXPECT_EQ(error_of(replaced(spherical_file, "format = 1", "format = \"1\"")),
            err("1:10", "'format' must be an integer, not a string"));
}

TEST(DerivationLoader, MethodMustBeKnown) {
  EXPECT_EQ(error_of(replaced(spherical_file, "method = \"spherical\"", "method = \"algebra\"")),
            err("4:10",
                "unknown method 'algebra' (methods: spherical, substitution, "
                "matrix-product)"));
}

TEST(DerivationLoader, WrongTypesAreReportedAtTheValue) {
  EXPECT_EQ(error_of(replaced(spherical_file, "figure = 3", "figure = 3.5")),
            err("26:10", "'figure' must be an integer, not a floating-point number"));
  EXPECT_EQ(error_of(replaced(spherical_file, "figure = 3", "figure = 0")),
            err("26:10", "'figure' must be a positive integer, not 0"));
  EXPECT_EQ(error_of(replaced(spherical_file, "title = \"Minimal spherical\"", "title = true")),
            err("2:9", "'title' must be a string, not a boolean"));
  EXPECT_EQ(error_of(replaced(spherical_file, "arc = [\"x\", \"y*\"]", "arc = [\"x\", 2]")),
            err("28:13", "each entry of 'arc' must be a string, not an integer"));
  EXPECT_EQ(error_of(replaced(spherical_file, "[[steps]]\n", "[steps]\n")),
            err("23:1", "'steps' must be an array of tables ([[steps]]), not a table"));
}

// ------------------------------------------------------------------ angles

TEST(DerivationLoader, AngleNamesAreUnreservedIdentifiers) {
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

TEST(DerivationLoader, AnglesNeedTexAndATwoEntryDomain) {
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

TEST(DerivationLoader, AnglesAreDeclaredInFileOrder) {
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

TEST(DerivationLoader, ReadsTheReferenceConvention) {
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

TEST(DerivationLoader, ReferenceConventionIsChecked) {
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

// ------------------------------------------------------------------ axes and points

TEST(DerivationLoader, AxesNameThreeDistinctKnownPoints) {
  EXPECT_EQ(
      error_of(replaced(spherical_file, "new = [\"x\", \"y\", \"z\"]", "new = [\"x\", \"y\"]")),
      err("12:7", "'new' must name 3 points, not 2"));
  EXPECT_EQ(error_of(replaced(spherical_file, "old = [\"x*\", \"y*\", \"z*\"]",
                              "old = [\"x*\", \"x*\", \"z*\"]")),
            err("13:14", "'old' names 'x*' twice"));
  EXPECT_EQ(error_of(replaced(spherical_file, "new = [\"x\", \"y\", \"z\"]",
                              "new = [\"x\", \"y\", \"w\"]")),
            err("12:18", "unknown point 'w' (points: x*, y*, z*, x, y, z)"));
}

TEST(DerivationLoader, PointsAreAnAxisOrARotatedPoint) {
  EXPECT_EQ(error_of(replaced(spherical_file, "\"z\" = { axis = \"z\" }",
                              "\"z\" = { axis = \"z\", rotate = \"x\" }")),
            err("21:21",
                "point 'z' has both 'axis' and 'rotate'; give either axis, or rotate, "
                "about and angle"));
  EXPECT_EQ(
      error_of(replaced(spherical_file, "\"z\" = { axis = \"z\" }", "\"z\" = { note = \"?\" }")),
      err("21:1",
          "point 'z' is neither an original axis (axis = \"x\") nor a rotated "
          "point (rotate, about and angle)"));
  EXPECT_EQ(
      error_of(replaced(spherical_file, "about = \"z*\", angle = 'phi' }", "angle = 'phi' }")),
      err("19:1", "point 'x' has no 'about'"));
  EXPECT_EQ(error_of(replaced(spherical_file, "\"z\" = { axis = \"z\" }", "\"z\" = \"z\"")),
            err("21:7",
                "point 'z' must be a table, as { axis = \"x\" } or { rotate = \"x*\", "
                "about = \"z*\", angle = 'phi' }, not a string"));
  EXPECT_EQ(error_of(replaced(spherical_file, "\"z\" = { axis = \"z\" }",
                              "\"z\" = { axis = \"z\", colour = 1 }")),
            err("21:21",
                "unknown key 'colour' in point 'z'; expected one of: axis, rotate, "
                "about, angle, note"));
  EXPECT_EQ(error_of(replaced(spherical_file, "\"z\" = { axis = \"z\" }",
                              "\"z\" = { axis = \"z\" }\n\"z z\" = { axis = \"z\" }")),
            err("22:1", "point label 'z z' must be non-empty, without spaces"));
}

TEST(DerivationLoader, PointsReferOnlyToPointsAboveThem) {
  EXPECT_EQ(
      error_of(replaced(spherical_file, "\"x\" = { rotate = \"x*\"", "\"x\" = { rotate = \"q\"")),
      err("19:18", "unknown point 'q' (defined so far: x*, y*, z*)"));
  EXPECT_EQ(
      error_of(replaced(spherical_file, "\"x\" = { rotate = \"x*\"", "\"x\" = { rotate = \"x\"")),
      err("19:18",
          "point 'x' is used before it is defined (points may only refer to "
          "points above them)"));
  // toml++ sorts its tables; the loader keeps the file's order.
  const std::string reordered =
      replaced(replaced(spherical_file, "\"z\" = { axis = \"z\" }\n", ""),
               "\"x*\" = { axis = \"x\" }", "\"z\" = { axis = \"z\" }\n\"x*\" = { axis = \"x\" }");
  const Derivation d = load_text(reordered, "t.toml");
  EXPECT_EQ(d.points.front().name.text, "z");
}

// ------------------------------------------------------------------ steps

TEST(DerivationLoader, StepsNeedTheirKeysAtTheTableHeader) {
  EXPECT_EQ(error_of(replaced(spherical_file, "id = \"a12\"\n", "")),
            err("23:1", "this step has no 'id'"));
  const std::string second = std::string(spherical_file) +
                             "\n[[steps]]\nid = \"a13\"\ntarget = \"a13\"\narc = [\"x\", "
                             "\"z*\"]\ntriangle = [\"x\", \"z*\", \"y*\"]\nrule = "
                             "\"arc-sum\"\ninstance = 'cos(phi)'\nresult = 'cos(phi)'\n";
  EXPECT_EQ(error_of(second),
            err(at(second, "[[steps]]\nid = \"a13\""), "step 'a13' has no 'equation'"));
  const std::string duplicate =
      replaced(second, "id = \"a13\"", "id = \"a12\"\nequation = \"(4)\"");
  EXPECT_EQ(error_of(duplicate), err(at(duplicate, "\"a12\"\nequation = \"(4)\""),
                                     "duplicate step id 'a12' (first at line 24)"));
}

TEST(DerivationLoader, StepTargetArcTriangleAndRuleAreChecked) {
  EXPECT_EQ(error_of(replaced(spherical_file, "target = \"a12\"", "target = \"a41\"")),
            err("27:10",
                "'target' must be an entry of the rotation matrix, a11 to a33, not "
                "'a41'"));
  EXPECT_EQ(
      error_of(replaced(spherical_file, "arc = [\"x\", \"y*\"]", "arc = [\"x\", \"y*\", \"z\"]")),
      err("28:7", "'arc' must name 2 points, not 3"));
  EXPECT_EQ(error_of(replaced(spherical_file, "triangle = [\"x\", \"y*\", \"x*\"]",
                              "triangle = [\"x\", \"y*\", \"x\"]")),
            err("29:24", "'triangle' names 'x' twice"));
  EXPECT_EQ(
      error_of(replaced(spherical_file, "rule = \"arc-difference\"", "rule = \"law-of-tangents\"")),
      err("31:8",
          "unknown rule 'law-of-tangents' (rules: right-triangle, law-of-cosines, "
          "arc-sum, arc-difference)"));
}

// derives = [...] declares the subset of the a_ij a file derives
// (docs/derivation-format.md); each value is checked where it stands.
TEST(DerivationLoader, DerivesNamesDistinctEntriesOfTheMatrix) {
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

// Regression: law-of-sines and law-of-cosines-for-angles were catalogued, but
// no step could be PROVED with them (steps target arcs, not angles); they
// are withdrawn, so naming one is a positioned error like any unknown rule.
TEST(DerivationLoader, WithdrawnAngleRulesAreRejectedWithTheirPosition) {
  for (const char* rule : {"law-of-sines", "law-of-cosines-for-angles"}) {
    EXPECT_EQ(
        error_of(replaced(spherical_file, "rule = \"arc-difference\"",
                          std::string("rule = \"") + rule + "\"")),
        err("31:8", std::string("unknown rule '") + rule +
                        "' (rules: right-triangle, law-of-cosines, arc-sum, arc-difference)"));
  }
}

// ------------------------------------------------------------------ claims

TEST(DerivationLoader, EachClaimStatesExactlyOneThing) {
  EXPECT_EQ(error_of(replaced(spherical_file, "arc = [\"x*\", \"y*\"]\nvalue = '90deg'\n", "")),
            err("36:1",
                "claim 1 of step 'a12' states nothing; give one of 'arc', 'angle', "
                "'right-angle' or 'pole'"));
  EXPECT_EQ(error_of(replaced(spherical_file, "arc = [\"x*\", \"y*\"]\n",
                              "arc = [\"x*\", \"y*\"]\nangle = [\"x\", \"y\", \"z\"]\n")),
            err("38:1",
                "claim 1 of step 'a12' has both 'arc' and 'angle'; a claim states one "
                "thing"));
  EXPECT_EQ(error_of(replaced(spherical_file, "angle = [\"x\", \"z*\", \"x*\"]",
                              "angle = [\"x\", \"z*\"]")),
            err("51:9", "'angle' must name 3 points, not 2"));
  EXPECT_EQ(error_of(replaced(spherical_file, "right-angle = [\"x\", \"x*\", \"y*\"]",
                              "right-angle = [\"x\", \"x*\", \"q\"]")),
            err("42:27", "unknown point 'q' (points: x*, y*, z*, x, y, z)"));
  EXPECT_THAT(
      errors_of(replaced(spherical_file, "why = \"a right angle\"", "because = \"a right angle\"")),
      ElementsAre(err("41:1", "claim 2 of step 'a12' has no 'why'"),
                  err("43:1",
                      "unknown key 'because' in [[steps.claims]]; expected one "
                      "of: arc, angle, right-angle, pole, equator, value, why")));
}

TEST(DerivationLoader, ClaimValuesAndEquatorsBelongToTheirKinds) {
  EXPECT_EQ(error_of(replaced(spherical_file, "value = '90deg'\n", "")),
            err("36:1", "claim 1 of step 'a12' has no 'value'"));
  EXPECT_EQ(error_of(replaced(spherical_file, "why = \"a right angle\"",
                              "value = '90deg'\nwhy = \"a right angle\"")),
            err("43:1", "'value' is only for arc and angle claims"));
  EXPECT_EQ(error_of(replaced(spherical_file, "why = \"axes are orthogonal\"",
                              "equator = [\"x\", \"y\"]\nwhy = \"axes are orthogonal\"")),
            err("39:1", "'equator' is only for pole claims"));
  EXPECT_EQ(
      error_of(replaced(spherical_file, "equator = [\"x*\", \"y*\", \"x\"]", "equator = [\"x*\"]")),
      err("47:11", "'equator' must name at least 2 points, not 1"));
  EXPECT_EQ(error_of(replaced(spherical_file, "equator = [\"x*\", \"y*\", \"x\"]\n", "")),
            err("45:1", "claim 3 of step 'a12' has no 'equator'"));
  EXPECT_EQ(error_of(replaced(spherical_file, "why = \"a pole\"", "why = \"\"")),
            err("48:7", "'why' must not be empty"));
}

// ------------------------------------------------------------------ expressions

TEST(DerivationLoader, ExpressionErrorsPointIntoTheFile) {
  const std::string text =
      replaced(spherical_file, "instance = 'cos(90deg - phi)'", "instance = 'cos(phi) +'");
  EXPECT_EQ(at(text, "'cos(phi) +'", 11), "32:23");  // the closing quote
  EXPECT_EQ(error_of(text),
            err("32:23", "expected an expression, found the end of the expression"));
  EXPECT_EQ(error_of(replaced(spherical_file, "angle = 'phi' }", "angle = 'theta' }")),
            err("19:47", "unknown symbol 'theta' (declared: phi)"));
  EXPECT_EQ(error_of(replaced(spherical_file, "'0deg', '90deg'", "'0deg', '90 deg'")),
            err("9:23", "'deg' must follow its number directly, as in 90deg"));
}

TEST(DerivationLoader, ExpressionsMustBeSingleLineLiteralStrings) {
  EXPECT_EQ(error_of(replaced(spherical_file, "result = 'sin(phi)'", "result = \"sin(phi)\"")),
            err("33:10",
                "'result' is a \"double-quoted\" string; write expressions in literal "
                "strings ('...') so positions inside them are exact"));
  EXPECT_EQ(error_of(replaced(spherical_file, "result = 'sin(phi)'", "result = '''sin(phi)'''")),
            err("33:10",
                "'result' is a multi-line string; write expressions on one line, in a "
                "literal string ('...')"));
  EXPECT_EQ(error_of(replaced(spherical_file, "result = 'sin(phi)'", "result = 1")),
            err("33:10",
                "'result' must be an expression in a literal string ('...'), not an "
                "integer"));
  EXPECT_EQ(error_of(replaced(spherical_file, "['0deg', '90deg']", "[\"0deg\", '90deg']")),
            err("9:11",
                "the lower bound of 'domain' is a \"double-quoted\" string; write "
                "expressions in literal strings ('...') so positions inside them are "
                "exact"));
}

TEST(DerivationLoader, ExpressionLimitsArePassedToTheParser) {
  LoadLimits limits;
  limits.expressions.max_depth = 2;
  EXPECT_THAT(
      errors_of(replaced(spherical_file, "result = 'sin(phi)'", "result = '(((phi)))'"), limits),
      ElementsAre(err("33:13",
                      "expression nested deeper than 2 levels (raise it with "
                      "--max-depth)")));
}

// ------------------------------------------------------------------ many errors

TEST(DerivationLoader, ReportsEverySchemaErrorInFileOrder) {
  std::string text = replaced(spherical_file, "rule = \"arc-difference\"", "rule = \"x\"");
  text = replaced(text, "figure = 3", "figure = \"3\"");
  text = replaced(text, "tex = '\\varphi'\n", "");  // read before the steps, reported first
  text = replaced(text, "\"x\" = { rotate = \"x*\"", "\"x\" = { rotate = \"q\"");
  text = replaced(text, "why = \"a pole\"", "");
  EXPECT_THAT(errors_of(text),
              ElementsAre(err("7:1", "angle 'phi' has no 'tex'"),
                          err("18:18", "unknown point 'q' (defined so far: x*, y*, z*)"),
                          err("25:10", "'figure' must be an integer, not a string"),
                          err("30:8",
                              "unknown rule 'x' (rules: right-triangle, law-of-cosines, arc-sum, "
                              "arc-difference)"),
                          err("44:1", "claim 3 of step 'a12' has no 'why'")));
}

TEST(DerivationLoader, TooManyErrorsAreSummedUpInOneLine) {
  std::string text = replaced(spherical_file, "rule = \"arc-difference\"", "rule = \"x\"");
  text = replaced(text, "figure = 3", "figure = \"3\"");
  text = replaced(text, "why = \"a pole\"", "");
  LoadLimits limits;
  limits.max_errors = 2;
  const auto lines = errors_of(text, limits);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[2], err("45:1", "too many errors: 1 more not shown"));
}

TEST(DerivationLoader, LoadErrorWhatJoinsTheLines) {
  const LoadError error({{"a", {1, 1}, dc::diag::Severity::error, "x", {}},
                         {"a", {2, 1}, dc::diag::Severity::error, "y", {}}});
  EXPECT_STREQ(error.what(), "a:1:1: error: x\na:2:1: error: y");
  EXPECT_THAT(error.lines(), ElementsAre("a:1:1: error: x", "a:2:1: error: y"));
}

// ------------------------------------------------------------------ matrix-product

TEST(DerivationLoader, MatrixProductNamesAndShapesAreChecked) {
  const std::string_view m = matrix_product_file;
  EXPECT_EQ(error_of(replaced(m, "rotation-matrix = \"R\"", "rotation-matrix = \"Q\"")),
            err("5:19", "unknown product 'Q' (products: P, R)"));
  EXPECT_EQ(error_of(replaced(m, "product = \"P\"", "product = \"Q\"")),
            err("36:11", "unknown product 'Q' (products: P, R)"));
  EXPECT_EQ(error_of(replaced(m, "target = \"p11\"", "target = \"P11\"")),
            err("37:10",
                "'target' must be a lowercase letter and a row and a column from 1 to "
                "3, as p12, not 'P11'"));
  EXPECT_EQ(error_of(replaced(m, "entries = [['1', '0', '0'], ", "entries = [")),
            err("18:11", "'entries' must have 3 rows, not 2"));
  EXPECT_EQ(error_of(replaced(m, "['0', 'cos(omega)', 'sin(omega)']", "['0', 'cos(omega)']")),
            err("18:29", "row 2 of 'entries' must have 3 entries, not 2"));
  EXPECT_EQ(error_of(replaced(m, "entries = [['1',", "entries = [[1,")),
            err("18:13",
                "entry (1, 1) of 'entries' must be an expression in a literal string "
                "('...'), not an integer"));
  EXPECT_EQ(error_of(replaced(m, "axis = \"y\"", "axis = \"w\"")),
            err("21:8", "'axis' must be \"x\", \"y\" or \"z\", not 'w'"));
  EXPECT_EQ(error_of(replaced(m, "axis = \"y\"", "axis = \"y\"\ncolour = 1")),
            err("22:1",
                "unknown key 'colour' in [matrices.phi]; expected one of: axis, angle, "
                "entries"));
}

TEST(DerivationLoader, ProductFactorsAreMatricesOrEarlierProducts) {
  const std::string_view m = matrix_product_file;
  EXPECT_EQ(
      error_of(replaced(m, "factors = [\"phi\", \"omega\"]", "factors = [\"kappa\", \"omega\"]")),
      err("27:12", "unknown factor 'kappa' (matrices: omega, phi)"));
  EXPECT_EQ(error_of(replaced(m, "factors = [\"phi\", \"omega\"]", "factors = [\"R\", \"omega\"]")),
            err("27:12",
                "product 'R' is used before it is defined (a product's factors are "
                "matrices or products above it)"));
  EXPECT_EQ(error_of(replaced(m, "factors = [\"P\", \"omega\"]", "factors = [\"P\", \"Q\"]")),
            err("31:17", "unknown factor 'Q' (matrices: omega, phi; products so far: P)"));
  EXPECT_EQ(error_of(replaced(m, "factors = [\"P\", \"omega\"]", "factors = []")),
            err("31:11", "'factors' must name at least one matrix or product"));
  const std::string third = std::string(m.substr(0, m.find("[[steps]]"))) +
                            "[[products]]\nname = \"phi\"\nfactors = [\"P\"]\n\n[[products]]\nname "
                            "= \"P\"\nfactors = [\"R\"]\n\n" +
                            std::string(m.substr(m.find("[[steps]]")));
  EXPECT_THAT(errors_of(third), ElementsAre(err("34:8", "product 'phi' has the name of a matrix"),
                                            err("38:8",
                                                "duplicate product name 'P' (first at "
                                                "line 26)")));
  EXPECT_EQ(error_of(replaced(m, "rotation-matrix = \"R\"", "rotation-matrix = \"R\"\naxes = 1")),
            err("6:1",
                "unknown key 'axes' at the top level of a matrix-product derivation; "
                "expected one of: format, title, source, method, note, reference, angles, "
                "rotation-matrix, matrices, products, derives, steps"));
}

// ------------------------------------------------------------------ substitution

TEST(DerivationLoader, CoordinatesAreThreeDistinctNewIdentifiers) {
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

TEST(DerivationLoader, RotationsChainTheirFrames) {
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

TEST(DerivationLoader, EquationsDefineExactlyTheNewCoordinates) {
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

TEST(DerivationLoader, SubstitutionStepsDefineCoordinatesOfTheLastFrame) {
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

// ------------------------------------------------------------------ files

TEST(DerivationLoader, RefusesAMissingFile) {
  const std::string dir = test::make_temp_dir();
  const std::string path = dir + "/absent.toml";
  EXPECT_THAT(file_errors_of(path),
              ElementsAre(path + ":1:1: error: cannot read the file: No such file or directory"));
  std::filesystem::remove_all(dir);
}

TEST(DerivationLoader, RefusesADirectory) {
  const std::string dir = test::make_temp_dir();
  EXPECT_THAT(file_errors_of(dir),
              ElementsAre(dir + ":1:1: error: this is a directory, not a derivation file"));
  std::filesystem::remove_all(dir);
}

TEST(DerivationLoader, RefusesAFifoWithoutBlocking) {
  const std::string dir = test::make_temp_dir();
  const std::string fifo = dir + "/pipe.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT(file_errors_of(fifo),
              ElementsAre(fifo + ":1:1: error: this is a FIFO, not a regular file; derivations "
                                 "are read from regular files only"));
  std::filesystem::remove_all(dir);
}

TEST(DerivationLoader, RefusesADevice) {
  EXPECT_THAT(file_errors_of("/dev/zero"),
              ElementsAre("/dev/zero:1:1: error: this is a character device, not a regular file; "
                          "derivations are read from regular files only"));
}

TEST(DerivationLoader, RefusesAFileOverTheSizeLimitBeforeReadingIt) {
  const std::string dir = test::make_temp_dir();
  const std::string path = dir + "/big.toml";
  write_file(path, std::string(101, '#'));
  LoadLimits limits;
  limits.max_file_bytes = 100;
  EXPECT_THAT(file_errors_of(path, limits),
              ElementsAre(path + ":1:1: error: the file is 101 bytes, over the limit of 100 bytes "
                                 "(raise it with --max-file-bytes)"));
  EXPECT_THAT(errors_of(std::string(101, '#'), limits),
              ElementsAre("t.toml:1:1: error: the file is 101 bytes, over the limit of 100 bytes "
                          "(raise it with --max-file-bytes)"));
  // The default limit is 4 MiB.
  write_file(path, std::string((4u << 20) + 1, '#'));
  EXPECT_THAT(file_errors_of(path),
              ElementsAre(path + ":1:1: error: the file is 4194305 bytes, over the limit of "
                                 "4194304 bytes (raise it with --max-file-bytes)"));
  std::filesystem::remove_all(dir);
}

TEST(DerivationLoader, RefusesAnUnreadableFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads every file";
  const std::string dir = test::make_temp_dir();
  const std::string path = dir + "/secret.toml";
  write_file(path, spherical_file);
  ASSERT_EQ(::chmod(path.c_str(), 0), 0);
  EXPECT_THAT(file_errors_of(path),
              ElementsAre(path + ":1:1: error: cannot open the file: Permission denied"));
  std::filesystem::remove_all(dir);
}

TEST(DerivationLoader, LoadsAFileByItsPathAsGiven) {
  const std::string dir = test::make_temp_dir();
  write_file(dir + "/s.toml", spherical_file);
  EXPECT_EQ(load_file(dir + "/s.toml").file, dir + "/s.toml");
  std::filesystem::remove_all(dir);
}

TEST(DerivationLoader, ListsTheTomlFilesOfADirectorySorted) {
  const std::string dir = test::make_temp_dir();
  for (const char* name : {"b.toml", "a.toml", "c.txt", ".#lock.toml", "B.toml"}) {
    write_file(dir + "/" + name, "");
  }
  std::filesystem::create_directory(dir + "/sub.toml");
  write_file(dir + "/sub.toml/d.toml", "");
  EXPECT_THAT(derivation_files(dir),
              ElementsAre(dir + "/B.toml", dir + "/a.toml", dir + "/b.toml"));
  EXPECT_THAT(derivation_files(dir + "/"),
              ElementsAre(dir + "/B.toml", dir + "/a.toml", dir + "/b.toml"));
  EXPECT_THAT(derivation_files(dir + "/a.toml"), ElementsAre(dir + "/a.toml"));
  EXPECT_THAT(derivation_files(dir + "/missing.toml"), ElementsAre(dir + "/missing.toml"));
  std::filesystem::remove_all(dir);
}

// ------------------------------------------------------------------ the corpus

struct CorpusCase {
  const char* file;
  const char* expected;  // the error line, the path relative to the source tree
};

class FailCorpus : public ::testing::TestWithParam<CorpusCase> {};

TEST_P(FailCorpus, GivesTheExactErrorLine) {
  const std::string relative = std::string("tests/corpus/fail/") + GetParam().file;
  const std::string path = test::source_path(relative);
  const std::string expected = GetParam().expected;
  ASSERT_TRUE(expected.starts_with(relative + ":"));
  EXPECT_THAT(file_errors_of(path), ElementsAre(path + expected.substr(relative.size())));
  // The file's comment states the same line.
  std::ifstream in(path);
  std::string defect;
  std::string expectation;
  std::getline(in, defect);
  std::getline(in, expectation);
  EXPECT_TRUE(defect.starts_with("# Defect: ")) << defect;
  EXPECT_EQ(expectation, "# Expected: " + expected);
}

INSTANTIATE_TEST_SUITE_P(
    DerivationLoader, FailCorpus,
    ::testing::Values(
        CorpusCase{"duplicate-key.toml",
                   "tests/corpus/fail/duplicate-key.toml:32:1: error: duplicate key 'rule' "
                   "(already defined as a string)"},
        CorpusCase{"unknown-key.toml",
                   "tests/corpus/fail/unknown-key.toml:28:1: error: unknown key 'colour' in "
                   "[[steps]]; expected one of: id, equation, figure, target, arc, triangle, "
                   "transcribed, rule, instance, result, text, claims"},
        CorpusCase{"missing-field.toml",
                   "tests/corpus/fail/missing-field.toml:24:1: error: step 'a12' has no 'rule'"},
        CorpusCase{"unknown-point.toml",
                   "tests/corpus/fail/unknown-point.toml:30:24: error: unknown point 'q' "
                   "(points: x*, y*, z*, x, y, z)"},
        CorpusCase{"unknown-rule.toml",
                   "tests/corpus/fail/unknown-rule.toml:31:8: error: unknown rule "
                   "'law-of-tangents' (rules: right-triangle, law-of-cosines, arc-sum, "
                   "arc-difference)"},
        CorpusCase{"unknown-symbol.toml",
                   "tests/corpus/fail/unknown-symbol.toml:33:15: error: unknown symbol 'theta' "
                   "(declared: phi)"},
        CorpusCase{"wrong-type.toml",
                   "tests/corpus/fail/wrong-type.toml:27:10: error: 'figure' must be an "
                   "integer, not a string"},
        CorpusCase{"bad-expression.toml",
                   "tests/corpus/fail/bad-expression.toml:32:17: error: expected an expression, "
                   "found ')'"},
        CorpusCase{"basic-string-expression.toml",
                   "tests/corpus/fail/basic-string-expression.toml:33:10: error: 'result' is a "
                   "\"double-quoted\" string; write expressions in literal strings ('...') so "
                   "positions inside them are exact"},
        CorpusCase{"point-defined-later.toml",
                   "tests/corpus/fail/point-defined-later.toml:20:32: error: point 'y' is used "
                   "before it is defined (points may only refer to points above them)"}),
    [](const auto& corpus_case) {
      std::string name = corpus_case.param.file;
      name = name.substr(0, name.find('.'));
      std::replace(name.begin(), name.end(), '-', '_');
      return name;
    });

}  // namespace
}  // namespace dc::derivation

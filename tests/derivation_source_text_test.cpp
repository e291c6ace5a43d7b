// The derivation file's text before the schema: TOML syntax errors at their
// place, columns in code points, duplicate keys at the key, invalid UTF-8 at
// the bad byte, truncations and deep nesting refused without a crash.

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

TEST(DerivationSourceText, StringsWithBracketsDotsAndQuotesAreNotNesting) {
  std::string text(spherical_file);
  text = replaced(text, "title = \"Minimal spherical\"",
                  "title = \"a.b.c.d.e.f.g.h.i.j.k.l.m.n.o.p.q.r [[[[{{{{ \\\" # \"");
  text = replaced(text, "note = \"a note\"",
                  "note = \"\"\"\n[[[[ a.b.c.d.e.f.g.h.i.j.k.l.m.n.o.p.q.r \\\"\"\" \"\"\"\"");
  const Derivation d = load_text(text, "t.toml");
  EXPECT_EQ(d.note, "[[[[ a.b.c.d.e.f.g.h.i.j.k.l.m.n.o.p.q.r \"\"\" \"");
}

TEST(DerivationSourceText, TomlSyntaxErrorsArePositioned) {
  EXPECT_EQ(error_of("format = 1\ntitle = \"x\" y\n"),
            err("2:13",
                "Error while parsing key-value pair: expected a comment or whitespace, "
                "saw 'y'"));
}

TEST(DerivationSourceText, ColumnsCountCodePointsAfterAGreekLetter) {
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

TEST(DerivationSourceText, DuplicateKeysPointAtTheSecondKey) {
  EXPECT_EQ(error_of("a = 1\n  a   =   2\n"),
            err("2:3", "duplicate key 'a' (already defined as an integer)"));
  EXPECT_EQ(error_of("p = { a = 'x', a = 'y' }\n"),
            err("1:16", "duplicate key 'a' (already defined as a string)"));
  EXPECT_EQ(error_of("[t]\na = 1\n[t]\n"),
            err("3:1", "Error while parsing table header: cannot redefine existing table 't'"));
}

TEST(DerivationSourceText, InvalidUtf8IsReportedAtTheBadByte) {
  EXPECT_EQ(error_of("title = 'ω\xff'\n"),
            err("1:11", "invalid UTF-8 byte 0xFF (derivation files are UTF-8)"));
  EXPECT_EQ(
      error_of("a = 1\n# \xce\n"),
      err("2:3", "invalid UTF-8 sequence starting with byte 0xCE (derivation files are UTF-8)"));
  EXPECT_EQ(
      error_of("a = '\xed\xa0\x80'\n"),  // a UTF-16 surrogate
      err("1:6", "invalid UTF-8 sequence starting with byte 0xED (derivation files are UTF-8)"));
}

TEST(DerivationSourceText, NulBytesAreErrors) {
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

TEST(DerivationSourceText, EveryTruncationIsAnErrorNotACrash) {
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

TEST(DerivationSourceText, DeepNestingIsRefusedBeforeTomlPlusPlusRecurses) {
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

}  // namespace
}  // namespace dc::derivation

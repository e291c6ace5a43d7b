// The JUnit report's XML printer against tinyxml2's, which it replaces in the
// statically linked program: the same calls print the same bytes, on the
// shapes the report uses and on random trees with every escaped character.

#include <deque>
#include <random>
#include <string>
#include <tinyxml2.h>

#include <gtest/gtest.h>

#include "report/xml_printer.hpp"

namespace {

using dc::report::XmlPrinter;

// Calls both printers alike.
struct BothPrinters {
  XmlPrinter ours;
  tinyxml2::XMLPrinter theirs;
  std::deque<std::string> names;  // tinyxml2 keeps the open elements' names by pointer
  void declaration(const std::string& v) {
    ours.declaration(v);
    theirs.PushDeclaration(v.c_str());
  }
  void open(const std::string& n) {
    ours.open(n);
    theirs.OpenElement(names.emplace_back(n).c_str());
  }
  void attribute(const std::string& n, const std::string& v) {
    ours.attribute(n, v);
    theirs.PushAttribute(n.c_str(), v.c_str());
  }
  void text(const std::string& v) {
    ours.text(v);
    theirs.PushText(v.c_str());
  }
  void close() {
    ours.close();
    theirs.CloseElement();
  }
};

TEST(ReportXmlPrinter, PrintsTheJUnitShapeAsTinyxml2Does) {
  BothPrinters xml;
  xml.declaration(R"(xml version="1.0" encoding="UTF-8")");
  xml.open("testsuites");
  xml.attribute("name", "derivcheck");
  xml.open("testsuite");
  xml.attribute("name", "a \"quoted\" <file> & 'more'");
  xml.open("properties");
  xml.open("property");
  xml.attribute("value", "x");
  xml.close();
  xml.close();
  xml.open("testcase");
  xml.open("failure");
  xml.attribute("type", "REFUTED");
  xml.text("a < b && c > \"d\" 'e'\n  detail\n");
  xml.close();
  xml.close();
  xml.open("testcase");
  xml.close();
  xml.close();
  xml.close();
  EXPECT_EQ(xml.ours.str(), std::string(xml.theirs.CStr()));
  EXPECT_NE(xml.ours.str().find("&quot;quoted&quot; &lt;file&gt; &amp; &apos;more&apos;"),
            std::string::npos);
  EXPECT_NE(xml.ours.str().find("a &lt; b &amp;&amp; c &gt; \"d\" 'e'"), std::string::npos);
}

std::string random_text(std::mt19937& random) {
  static const std::string alphabet = "ab <>&\"'\n\t=/";
  std::uniform_int_distribution<std::size_t> length(0, 12), pick(0, alphabet.size() - 1);
  std::string s;
  for (std::size_t n = length(random); n > 0; --n) s += alphabet[pick(random)];
  return s;
}

// Elements with attributes, text, empty elements and children, nested to
// depth four, in every order the grammar allows.
void random_element(BothPrinters& xml, std::mt19937& random, int depth) {
  std::uniform_int_distribution<int> small(0, 3);
  xml.open("e" + std::to_string(depth));
  for (int a = small(random); a > 0; --a)
    xml.attribute("a" + std::to_string(a), random_text(random));
  const int shape = small(random);
  if (shape == 1) {
    xml.text(random_text(random));
  } else if (shape >= 2 && depth < 4) {
    for (int c = small(random) + 1; c > 0; --c) random_element(xml, random, depth + 1);
  }
  xml.close();
}

TEST(ReportXmlPrinter, PrintsRandomTreesAsTinyxml2Does) {
  std::mt19937 random(20261218);
  for (int round = 0; round < 300; ++round) {
    BothPrinters xml;
    if (round % 2 == 0) xml.declaration("xml version=\"1.0\"");
    random_element(xml, random, 0);
    ASSERT_EQ(xml.ours.str(), std::string(xml.theirs.CStr())) << "round " << round;
  }
}

}  // namespace

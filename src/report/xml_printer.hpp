#pragma once
// A streaming XML writer for the JUnit report, in the layout of tinyxml2's
// XMLPrinter (four-space indent, one element a line, text kept inline).
// Ours because Debian ships tinyxml2 only as a shared library, and the
// derivcheck program links its C++ dependencies statically (README,
// "Building"); tests/report_xml_printer_test.cpp checks it prints byte for
// byte what tinyxml2 prints.

#include <string>
#include <string_view>
#include <vector>

namespace dc::report {

class XmlPrinter {
 public:
  /// `<?value?>`, e.g. value = `xml version="1.0"`.
  void declaration(std::string_view value);
  void open(std::string_view name);
  /// An attribute of the element just opened; escapes & < > " '.
  void attribute(std::string_view name, std::string_view value);
  /// Text inside the open element; escapes & < >.
  void text(std::string_view value);
  void close();
  [[nodiscard]] const std::string& str() const { return out_; }

 private:
  void seal_open_element();
  void start_node();
  void indent(std::size_t depth);
  void escaped(std::string_view value, bool quotes);

  std::string out_;
  std::vector<std::string> open_;
  bool first_node_ = true;
  bool just_opened_ = false;
  // The depth whose element holds text: its closing tag stays on the
  // text's line (tinyxml2's _textDepth); -1 when none.
  long text_depth_ = -1;
};

}  // namespace dc::report

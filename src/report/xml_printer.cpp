#include "report/xml_printer.hpp"

namespace dc::report {

void XmlPrinter::seal_open_element() {
  if (!just_opened_) return;
  just_opened_ = false;
  out_ += '>';
}

void XmlPrinter::start_node() {
  seal_open_element();
  if (first_node_) {
    indent(open_.size());
  } else if (text_depth_ < 0) {
    out_ += '\n';
    indent(open_.size());
  }
  first_node_ = false;
}

void XmlPrinter::indent(std::size_t depth) { out_.append(4 * depth, ' '); }

void XmlPrinter::escaped(std::string_view value, bool quotes) {
  for (const char c : value) {
    switch (c) {
      case '&':
        out_ += "&amp;";
        break;
      case '<':
        out_ += "&lt;";
        break;
      case '>':
        out_ += "&gt;";
        break;
      case '"':
        out_ += quotes ? "&quot;" : "\"";
        break;
      case '\'':
        out_ += quotes ? "&apos;" : "'";
        break;
      default:
        out_ += c;
    }
  }
}

void XmlPrinter::declaration(std::string_view value) {
  start_node();
  out_ += "<?";
  out_ += value;
  out_ += "?>";
}

void XmlPrinter::open(std::string_view name) {
  start_node();
  open_.emplace_back(name);
  out_ += '<';
  out_ += name;
  just_opened_ = true;
}

void XmlPrinter::attribute(std::string_view name, std::string_view value) {
  out_ += ' ';
  out_ += name;
  out_ += "=\"";
  escaped(value, true);
  out_ += '"';
}

void XmlPrinter::text(std::string_view value) {
  text_depth_ = static_cast<long>(open_.size()) - 1;
  seal_open_element();
  escaped(value, false);
}

void XmlPrinter::close() {
  const std::string name = std::move(open_.back());
  open_.pop_back();
  if (just_opened_) {
    out_ += "/>";
  } else {
    if (text_depth_ < 0) {
      out_ += '\n';
      indent(open_.size());
    }
    out_ += "</";
    out_ += name;
    out_ += '>';
  }
  if (text_depth_ == static_cast<long>(open_.size())) text_depth_ = -1;
  if (open_.empty()) out_ += '\n';
  just_opened_ = false;
}

}  // namespace dc::report

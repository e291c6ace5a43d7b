#include "report/html_mathml.hpp"

#include <cctype>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "figures/svg_document.hpp"

namespace dc::report {
namespace {

using figures::xml_escape;

struct GreekName {
  std::string_view name, letter;
};
constexpr GreekName greek[] = {
    {"alpha", "α"}, {"beta", "β"},  {"gamma", "γ"},   {"delta", "δ"}, {"epsilon", "ε"},
    {"theta", "θ"}, {"kappa", "κ"}, {"lambda", "λ"},  {"mu", "μ"},    {"rho", "ρ"},
    {"sigma", "σ"}, {"tau", "τ"},   {"phi", "φ"},     {"chi", "χ"},   {"psi", "ψ"},
    {"omega", "ω"}, {"pi", "π"},    {"eta", "η"},     {"nu", "ν"},    {"xi", "ξ"},
    {"zeta", "ζ"},  {"iota", "ι"},  {"upsilon", "υ"},
};

bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// "phi" is φ, "a11" is a with the subscript 11, other names stay italic.
std::string identifier(const std::string& name) {
  for (const auto& g : greek)
    if (g.name == name) return "<mi>" + std::string(g.letter) + "</mi>";
  std::size_t end = name.size();
  while (end > 1 && digit(name[end - 1])) --end;
  if (end < name.size()) {
    return "<msub><mi>" + xml_escape(name.substr(0, end)) + "</mi><mn>" + name.substr(end) +
           "</mn></msub>";
  }
  return "<mi>" + xml_escape(name) + "</mi>";
}

class Reader {
 public:
  explicit Reader(std::string_view text) : text_(text) {}

  std::string expression() {
    std::string out = sum();
    skip_spaces();
    if (at_ < text_.size()) throw std::invalid_argument("trailing text");
    return out;
  }

 private:
  std::string sum() {
    std::string out = product();
    for (;;) {
      if (take('+')) {
        out += "<mo>+</mo>" + product();
      } else if (take('-')) {
        out += "<mo>\u2212</mo>" + product();
      } else {
        return out;
      }
    }
  }

  std::string product() {
    std::string out = unary();
    for (;;) {
      if (take('*')) {
        out += "<mo>\u2062</mo>" + unary();
      } else if (take('/')) {
        out = "<mfrac><mrow>" + out + "</mrow><mrow>" + unary() + "</mrow></mfrac>";
      } else {
        return out;
      }
    }
  }

  std::string unary() {
    if (take('-')) return "<mo>\u2212</mo>" + unary();
    return power();
  }

  std::string power() {
    std::string base = primary();
    if (!take('^')) return base;
    return "<msup><mrow>" + base + "</mrow><mrow>" + unary() + "</mrow></msup>";
  }

  std::string primary() {
    skip_spaces();
    if (take('(')) {
      std::string inner = sum();
      expect(')');
      return "<mrow><mo>(</mo>" + inner + "<mo>)</mo></mrow>";
    }
    if (at_ < text_.size() && (digit(text_[at_]) || text_[at_] == '.')) return number();
    const std::string name = word();
    if (name.empty()) throw std::invalid_argument("expected a value");
    if (!peek('(')) return identifier(name);
    take('(');
    std::string argument = sum();
    expect(')');
    if (name == "sqrt") return "<msqrt>" + argument + "</msqrt>";
    return "<mi>" + xml_escape(name) + "</mi><mo>\u2061</mo><mrow><mo>(</mo>" + argument +
           "<mo>)</mo></mrow>";
  }

  std::string number() {
    const std::size_t start = at_;
    while (at_ < text_.size() && (digit(text_[at_]) || text_[at_] == '.')) ++at_;
    std::string out = "<mn>" + std::string(text_.substr(start, at_ - start)) + "</mn>";
    if (text_.substr(at_, 3) == "deg" && (at_ + 3 == text_.size() || !name_char(text_[at_ + 3]))) {
      at_ += 3;
      out = "<mrow>" + out + "<mo>°</mo></mrow>";
    }
    return out;
  }

  std::string word() {
    const std::size_t start = at_;
    while (at_ < text_.size() && name_char(text_[at_])) ++at_;
    return std::string(text_.substr(start, at_ - start));
  }

  void skip_spaces() {
    while (at_ < text_.size() && text_[at_] == ' ') ++at_;
  }
  bool peek(char c) {
    skip_spaces();
    return at_ < text_.size() && text_[at_] == c;
  }
  bool take(char c) {
    if (!peek(c)) return false;
    ++at_;
    return true;
  }
  void expect(char c) {
    if (!take(c)) throw std::invalid_argument(std::string("expected '") + c + "'");
  }

  std::string_view text_;
  std::size_t at_ = 0;
};

}  // namespace

std::string mathml_expression(const std::string& text) {
  try {
    return "<mrow>" + Reader(text).expression() + "</mrow>";
  } catch (const std::invalid_argument&) {
    return "<mtext>" + xml_escape(text) + "</mtext>";
  }
}

std::string mathml_equation(const std::vector<std::string>& pieces) {
  std::string out = "<math display=\"block\">";
  for (std::size_t i = 0; i < pieces.size(); ++i)
    out += (i > 0 ? "<mo>=</mo>" : "") + mathml_expression(pieces[i]);
  return out + "</math>";
}

}  // namespace dc::report

#include "expr/parser.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>

#include <cln/integer.h>
#include <cln/rational.h>

#include "expr/lexer.hpp"

namespace dc::expr {
namespace {

using GiNaC::ex;
using GiNaC::numeric;
using Kind = SyntaxNode::Kind;
using namespace detail;  // the lexer

// Decimal digits of the integer |n|: exact up to 62 bits, above that an
// upper bound that is off by at most one (bits * log10(2), plus one).
std::size_t integer_digits(const numeric& n) {
  const numeric a = GiNaC::abs(n);
  const auto bits = cln::integer_length(cln::the<cln::cl_I>(a.to_cl_N()));
  if (bits <= 62) {
    std::size_t digits = 1;
    for (long v = a.to_long(); v >= 10; v /= 10) ++digits;
    return digits;
  }
  return static_cast<std::size_t>(static_cast<double>(bits) * 0.30103) + 1;
}

// Decimal digits of |q|'s numerator plus its denominator's (none for an
// integer): q^k has at most k times as many, which bounds what GiNaC computes.
std::size_t decimal_digits(const numeric& q) {
  return integer_digits(q.numer()) + (q.is_integer() ? 0 : integer_digits(q.denom()));
}

// Digits of the numbers GiNaC will compute when it evaluates base^n: it
// distributes integer powers over a product's numeric factors and multiplies
// exponents of numeric powers (sqrt(2)^n), eagerly.
double digits_after_power(const ex& base, const numeric& n) {
  const double scale = std::abs(n.to_double());
  if (GiNaC::is_a<numeric>(base))
    return static_cast<double>(decimal_digits(GiNaC::ex_to<numeric>(base))) * scale;
  if (GiNaC::is_a<GiNaC::power>(base) && GiNaC::is_a<numeric>(base.op(0)) &&
      GiNaC::is_a<numeric>(base.op(1))) {
    return static_cast<double>(decimal_digits(GiNaC::ex_to<numeric>(base.op(0)))) *
           std::abs(GiNaC::ex_to<numeric>(base.op(1)).to_double()) * scale;
  }
  if (GiNaC::is_a<GiNaC::mul>(base)) {
    double total = 0;
    for (std::size_t i = 0; i < base.nops(); ++i) total += digits_after_power(base.op(i), n);
    return total;
  }
  return 0;
}

// Upper bounds on the decimal digits of the numbers in an operand that GiNaC
// combines with other operands' numbers when it builds a sum or a product:
// the operand itself, its operands and theirs (coefficients of a sum's terms,
// a product's coefficient, the bases and exponents of its powers).
struct CombinableDigits {
  std::size_t numerator = 0;
  std::size_t denominator = 0;  ///< 0 when all of them are integers
};

void widen(CombinableDigits& digits, const numeric& q) {
  const auto length = [](const numeric& n) {
    return static_cast<std::size_t>(
               static_cast<double>(cln::integer_length(cln::the<cln::cl_I>(n.to_cl_N()))) *
               0.30103) +
           1;
  };
  digits.numerator = std::max(digits.numerator, length(q.numer()));
  if (!q.is_integer()) digits.denominator = std::max(digits.denominator, length(q.denom()));
}

CombinableDigits combinable_digits(const ex& e) {
  CombinableDigits digits;
  const auto visit = [&](const ex& x) {
    if (GiNaC::is_a<numeric>(x) && GiNaC::ex_to<numeric>(x).is_rational()) {
      widen(digits, GiNaC::ex_to<numeric>(x));
    }
  };
  visit(e);
  if (GiNaC::is_a<GiNaC::function>(e)) return digits;  // its argument is not combined
  for (std::size_t i = 0; i < e.nops(); ++i) {
    const ex child = e.op(i);
    visit(child);
    if (GiNaC::is_a<GiNaC::function>(child)) continue;
    for (std::size_t k = 0; k < child.nops(); ++k) visit(child.op(k));
  }
  return digits;
}

std::size_t decimal_digits_of(std::size_t n) { return std::to_string(n).size(); }

// The operands of one sum or product. GiNaC rebuilds a sum or product from
// scratch for each operator, so a chain of n distinct operands costs n^2:
// after the first few operators (built one by one, as they always were), the
// rest are gathered and built at once, in n log n. Also bounds the digits of
// the numbers GiNaC will compute from them: a sum of fractions has a
// denominator of at most the product of theirs.
class Operands {
 public:
  /// Operators combined one by one before the rest are gathered: enough for
  /// any hand-written expression, so their structure is as GiNaC builds it.
  static constexpr std::size_t built_one_by_one = 64;

  enum class Kind { sum, product };

  Operands(Kind kind, ex first) : kind_(kind), result_(std::move(first)) { count(result_); }

  /// Counts the numbers of the next operand into digits(), before append().
  void count(const ex& operand) {
    const CombinableDigits d = combinable_digits(operand);
    max_numerator_ = std::max(max_numerator_, d.numerator);
    numerator_sum_ += d.numerator;
    denominator_sum_ += d.denominator;
    ++count_;
  }

  /// Appends `operand` (already negated or inverted), written after `op`.
  template <typename Guard>
  void append(ex operand, const Token& op, Guard guarded) {
    if (count_ <= built_one_by_one) {
      result_ =
          guarded(op, [&] { return kind_ == Kind::sum ? result_ + operand : result_ * operand; });
      return;
    }
    if (gathered_.empty()) {
      first_gathered_ = op;
      gathered_.push_back(result_);
    }
    gathered_.push_back(std::move(operand));
  }

  template <typename Guard>
  ex build(Guard guarded) {
    if (gathered_.empty()) return result_;
    return guarded(first_gathered_, [&] {
      if (kind_ == Kind::sum) return ex(GiNaC::dynallocate<GiNaC::add>(gathered_));
      return ex(GiNaC::dynallocate<GiNaC::mul>(gathered_));
    });
  }

  /// At most the digits of any number GiNaC computes for this sum or product.
  [[nodiscard]] std::size_t digits() const {
    const std::size_t count_digits = decimal_digits_of(count_);
    if (kind_ == Kind::sum) return max_numerator_ + 2 * denominator_sum_ + count_digits;
    return numerator_sum_ + 2 * denominator_sum_ + count_digits;
  }

 private:
  Kind kind_;
  ex result_;
  GiNaC::exvector gathered_;
  Token first_gathered_;
  std::size_t count_ = 0;
  std::size_t max_numerator_ = 0;
  std::size_t numerator_sum_ = 0;
  std::size_t denominator_sum_ = 0;
};

class Parser {
 public:
  Parser(std::string_view text, SymbolTable& symbols, const Limits& limits, SourcePosition origin)
      : lexer_(text, origin, limits), symbols_(symbols), limits_(limits) {
    current_ = lexer_.next();
  }

  Parsed parse_all() {
    Parsed result = parse_sum(0);
    if (current_.kind == TokenKind::right_paren) {
      throw SourceError(current_.position, "unmatched ')'");
    }
    if (current_.kind != TokenKind::end) {
      throw SourceError(current_.position, "expected an operator before " + describe(current_) +
                                               (current_.kind == TokenKind::identifier ||
                                                        current_.kind == TokenKind::number ||
                                                        current_.kind == TokenKind::left_paren
                                                    ? " (write '*' to multiply)"
                                                    : ""));
    }
    return result;
  }

 private:
  void advance() { current_ = lexer_.next(); }

  // `guarded` as a function object, for Operands.
  auto guard() const {
    return [this](const Token& at, auto build) { return guarded(at, build); };
  }

  void enter(std::size_t depth, const Token& at) const {
    if (depth > limits_.max_depth) {
      throw SourceError(at.position, "expression nested deeper than " +
                                         std::to_string(limits_.max_depth) +
                                         " levels (raise it with --max-depth)");
    }
  }

  // sum := product (('+' | '-') product)*
  Parsed parse_sum(std::size_t depth) {
    Parsed first = parse_product(depth);
    std::vector<SyntaxTree> written{first.syntax};
    Operands terms(Operands::Kind::sum, std::move(first.value));
    while (current_.kind == TokenKind::plus || current_.kind == TokenKind::minus) {
      const Token op = current_;
      advance();
      Parsed term = parse_product(depth);
      if (op.kind == TokenKind::minus) {
        term.value = guarded(op, [&] { return -term.value; });
        term.syntax = make_node(Kind::negate, {term.syntax}, op.position, term.value);
      }
      written.push_back(term.syntax);
      terms.count(term.value);
      check_number_digits(terms.digits(), op, "sum");
      terms.append(std::move(term.value), op, guard());
    }
    return combined(Kind::sum, std::move(written), terms.build(guard()));
  }

  // One operand stays itself; several become one node at the first's place.
  static Parsed combined(Kind kind, std::vector<SyntaxTree> written, ex value) {
    if (written.size() == 1) return Parsed{std::move(value), written.front()};
    const SourcePosition at = written.front()->position;
    SyntaxTree node = make_node(kind, std::move(written), at, value);
    return Parsed{std::move(value), std::move(node)};
  }

  // product := unary (('*' | '/') unary)*
  Parsed parse_product(std::size_t depth) {
    const Token first = current_;
    Parsed head = parse_unary(depth);
    std::vector<SyntaxTree> written{head.syntax};
    Operands factors(Operands::Kind::product, std::move(head.value));
    bool several = false;
    while (current_.kind == TokenKind::star || current_.kind == TokenKind::slash) {
      const Token op = current_;
      advance();
      Parsed factor = parse_unary(depth);
      if (op.kind == TokenKind::slash) {
        if (factor.value.is_zero()) throw SourceError(op.position, "division by zero");
        factor.value = guarded(op, [&] { return GiNaC::pow(factor.value, -1); });
        factor.syntax = make_node(Kind::reciprocal, {factor.syntax}, op.position, factor.value);
      }
      written.push_back(factor.syntax);
      factors.count(factor.value);
      check_number_digits(factors.digits(), op, "product");
      factors.append(std::move(factor.value), op, guard());
      several = true;
    }
    const ex product = factors.build(guard());
    if (several) check_exponents(product, first, "the powers of this product combine to");
    return combined(Kind::product, std::move(written), product);
  }

  // Refuses an operand before GiNaC computes with it when the numbers of its
  // sum or product could grow past the limit.
  void check_number_digits(std::size_t digits, const Token& at, const char* what) const {
    if (digits <= limits_.max_number_digits) return;
    throw SourceError(at.position, std::string("this ") + what + " may make a number of " +
                                       std::to_string(digits) + " digits, over the limit of " +
                                       std::to_string(limits_.max_number_digits) +
                                       " (raise it with --max-number-digits)");
  }

  // GiNaC merges powers of a common base, x^a * x^b = x^(a+b) and
  // (x^a)^n = x^(a n): the limit on exponents holds for the merged ones too.
  void check_exponents(const ex& e, const Token& at, const char* how) const {
    const auto check = [&](const ex& factor) {
      if (!GiNaC::is_a<GiNaC::power>(factor) || !GiNaC::is_a<numeric>(factor.op(1))) return;
      const numeric& n = GiNaC::ex_to<numeric>(factor.op(1));
      if (GiNaC::abs(n) <= numeric(limits_.max_exponent)) return;
      throw SourceError(at.position, std::string(how) + " the exponent " + print_rational(n) +
                                         ", larger than the limit of " +
                                         std::to_string(limits_.max_exponent) +
                                         " (raise it with --max-exponent)");
    };
    check(e);
    if (GiNaC::is_a<GiNaC::mul>(e)) {
      for (std::size_t i = 0; i < e.nops(); ++i) check(e.op(i));
    }
  }

  // unary := ('+' | '-') unary | power
  Parsed parse_unary(std::size_t depth) {
    if (current_.kind == TokenKind::plus || current_.kind == TokenKind::minus) {
      const Token op = current_;
      enter(depth + 1, op);
      advance();
      Parsed operand = parse_unary(depth + 1);
      if (op.kind == TokenKind::plus) return operand;
      ex negated = guarded(op, [&] { return -operand.value; });
      SyntaxTree node = make_node(Kind::negate, {operand.syntax}, op.position, negated);
      return Parsed{std::move(negated), std::move(node)};
    }
    return parse_power(depth);
  }

  // power := primary ('^' unary)?   (right-associative through unary)
  Parsed parse_power(std::size_t depth) {
    Parsed base = parse_primary(depth);
    if (current_.kind != TokenKind::caret) return base;
    const Token op = current_;
    enter(depth + 1, op);
    advance();
    const Token exponent_start = current_;
    Parsed exponent = parse_unary(depth + 1);
    ex power = build_power(base.value, exponent.value, op, exponent_start);
    SyntaxTree node =
        make_node(Kind::power, {base.syntax, exponent.syntax}, base.syntax->position, power);
    return Parsed{std::move(power), std::move(node)};
  }

  ex build_power(const ex& base, const ex& exponent, const Token& op, const Token& exponent_at) {
    if (GiNaC::is_a<numeric>(exponent)) {
      const numeric& n = GiNaC::ex_to<numeric>(exponent);
      if (!n.is_rational())
        throw SourceError(exponent_at.position, "exponent is not a real number");
      if (GiNaC::abs(n) > numeric(limits_.max_exponent)) {
        throw SourceError(exponent_at.position, "exponent " + print_rational(n) +
                                                    " is larger than the limit of " +
                                                    std::to_string(limits_.max_exponent) +
                                                    " (raise it with --max-exponent)");
      }
      if (base.is_zero() && !n.is_positive()) {
        throw SourceError(op.position, n.is_zero() ? "0^0 is undefined" : "division by zero");
      }
      if (GiNaC::is_a<numeric>(base) && GiNaC::ex_to<numeric>(base).is_negative() &&
          !n.is_integer()) {
        throw SourceError(op.position, "a negative number to a fractional power is not real");
      }
      const double digits = digits_after_power(base, n);
      if (digits > static_cast<double>(limits_.max_number_digits)) {
        throw SourceError(op.position, "this power makes a number of about " +
                                           std::to_string(static_cast<long long>(digits)) +
                                           " digits, over the limit of " +
                                           std::to_string(limits_.max_number_digits) +
                                           " (raise it with --max-number-digits)");
      }
    }
    const ex power = guarded(op, [&] { return GiNaC::pow(base, exponent); });
    check_exponents(power, op, "this power makes");
    return power;
  }

  Parsed parse_primary(std::size_t depth) {
    const Token t = current_;
    switch (t.kind) {
      case TokenKind::number:
        advance();
        return number_with_unit(t);
      case TokenKind::identifier:
        advance();
        return identifier(t, depth);
      case TokenKind::left_paren: {
        enter(depth + 1, t);
        advance();
        Parsed inner = parse_sum(depth + 1);
        expect_closing(t);
        return inner;
      }
      case TokenKind::degree_sign:
        throw SourceError(t.position, "a degree sign must follow a number, as in 90°");
      case TokenKind::end:
        throw SourceError(t.position, "expected an expression, found the end of the expression");
      default:
        throw SourceError(t.position, "expected an expression, found " + describe(t));
    }
  }

  void expect_closing(const Token& opening) {
    if (current_.kind == TokenKind::right_paren) {
      advance();
      return;
    }
    if (current_.kind == TokenKind::end) {
      throw SourceError(opening.position, "'(' is never closed");
    }
    throw SourceError(current_.position, "expected ')' before " + describe(current_));
  }

  Parsed number_with_unit(const Token& t) {
    const cln::cl_RA number = exact_number(t.text);
    const ex value = numeric(number);
    const bool deg_word = current_.kind == TokenKind::identifier && current_.text == "deg";
    if ((deg_word || current_.kind == TokenKind::degree_sign) && current_.touches_previous) {
      advance();
      // n degrees is the product (n/180) * pi.
      const cln::cl_RA fraction = number / 180;
      ex radians = value * GiNaC::Pi / 180;
      SyntaxTree node = make_node(Kind::product,
                                  {make_number(fraction, t.position, numeric(fraction)),
                                   make_node(Kind::pi, {}, t.position, GiNaC::Pi)},
                                  t.position, radians);
      return Parsed{std::move(radians), std::move(node)};
    }
    if (deg_word) {
      throw SourceError(current_.position, "'deg' must follow its number directly, as in 90deg");
    }
    if (current_.kind == TokenKind::degree_sign) {
      throw SourceError(current_.position, "'°' must follow its number directly, as in 90°");
    }
    return Parsed{value, make_number(number, t.position, value)};
  }

  static cln::cl_RA exact_number(const std::string& text) {
    const auto point = text.find('.');
    if (point == std::string::npos) return cln::cl_I(text.c_str());
    const std::string digits = text.substr(0, point) + text.substr(point + 1);
    const auto decimals = static_cast<uintL>(text.size() - point - 1);
    const cln::cl_I numerator(digits.c_str());
    const cln::cl_I denominator = cln::expt_pos(cln::cl_I(10), decimals);
    return numerator / denominator;
  }

  Parsed identifier(const Token& t, std::size_t depth) {
    const std::string& name = t.text;
    if (name == "pi") return Parsed{GiNaC::Pi, make_node(Kind::pi, {}, t.position, GiNaC::Pi)};
    const bool is_function = name == "sin" || name == "cos" || name == "tan" || name == "sqrt";
    if (current_.kind == TokenKind::left_paren) {
      if (!is_function) {
        throw SourceError(t.position,
                          "unknown function '" + name + "' (functions: sin, cos, tan, sqrt)");
      }
      const Token open = current_;
      enter(depth + 1, t);  // the call is the level: point at its name, as other errors do
      advance();
      const Parsed argument = parse_sum(depth + 1);
      expect_closing(open);
      ex value = apply_function(name, argument.value, t);
      const Kind kind = name == "sin"   ? Kind::sin
                        : name == "cos" ? Kind::cos
                        : name == "tan" ? Kind::tan
                                        : Kind::sqrt;
      SyntaxTree node = make_node(kind, {argument.syntax}, t.position, value);
      return Parsed{std::move(value), std::move(node)};
    }
    if (is_function) {
      throw SourceError(t.position,
                        "'" + name + "' needs an argument in parentheses, as in " + name + "(x)");
    }
    if (name == "deg") throw SourceError(t.position, "'deg' must follow a number, as in 90deg");
    if (auto symbol = symbols_.lookup(name)) {
      auto node = std::make_shared<SyntaxNode>();
      node->kind = Kind::symbol;
      node->position = t.position;
      node->symbol = *symbol;
      node->value = *symbol;
      return Parsed{*symbol, std::move(node)};
    }
    // A few names help; all of a hostile file's thousands would make each
    // message as long as the file.
    constexpr std::size_t max_names_shown = 20;
    std::string declared;
    const auto& known = symbols_.symbols();
    for (std::size_t i = 0; i < known.size() && i <= max_names_shown; ++i) {
      declared += (i == 0 ? "" : ", ") + (i == max_names_shown ? "…" : known[i].get_name());
    }
    throw SourceError(t.position, "unknown symbol '" + name + "'" +
                                      (declared.empty() ? "" : " (declared: " + declared + ")"));
  }

  ex apply_function(const std::string& name, const ex& argument, const Token& at) {
    if (name == "sqrt") {
      if (GiNaC::is_a<numeric>(argument) && GiNaC::ex_to<numeric>(argument).is_negative()) {
        throw SourceError(at.position, "square root of a negative number is not real");
      }
      return guarded(at, [&] { return GiNaC::pow(argument, GiNaC::ex(numeric(1, 2))); });
    }
    if (name == "sin") return guarded(at, [&] { return GiNaC::sin(argument); });
    if (name == "cos") return guarded(at, [&] { return GiNaC::cos(argument); });
    return guarded(at, [&] { return GiNaC::tan(argument); });
  }

  // Runs a GiNaC construction, turning its exceptions (a pole of tan, a
  // division by zero found during evaluation) into positioned errors.
  template <typename Build>
  ex guarded(const Token& at, Build build) const {
    ex result;
    try {
      result = build();
    } catch (const GiNaC::pole_error&) {
      throw SourceError(at.position, "division by zero (a pole) here");
    } catch (const std::domain_error& e) {
      throw SourceError(at.position, std::string("undefined: ") + e.what());
    } catch (const std::overflow_error&) {
      throw SourceError(at.position, "division by zero");
    } catch (const std::runtime_error& e) {
      throw SourceError(at.position, std::string("cannot evaluate: ") + e.what());
    }
    if (GiNaC::is_a<numeric>(result) && !GiNaC::ex_to<numeric>(result).is_real()) {
      throw SourceError(at.position, "the value here is not a real number");
    }
    return result;
  }

  static std::string print_rational(const numeric& n) {
    std::ostringstream s;
    s << n;
    return s.str();
  }

  Lexer lexer_;
  Token current_;
  SymbolTable& symbols_;
  const Limits& limits_;
};

}  // namespace

Parsed parse_written(std::string_view text, SymbolTable& symbols, const Limits& limits,
                     SourcePosition origin) {
  if (text.size() > limits.max_expression_bytes) {
    throw SourceError(origin, "expression is " + std::to_string(text.size()) +
                                  " bytes, over the limit of " +
                                  std::to_string(limits.max_expression_bytes) +
                                  " (raise it with --max-expression-bytes)");
  }
  return Parser(text, symbols, limits, origin).parse_all();
}

ex parse_expression(std::string_view text, SymbolTable& symbols, const Limits& limits,
                    SourcePosition origin) {
  return parse_written(text, symbols, limits, origin).value;
}

}  // namespace dc::expr

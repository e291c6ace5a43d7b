// The expression parser: syntax, exactness, positioned errors, limits.

#include <string>

#include <gtest/gtest.h>

#include "expr/parser.hpp"
#include "expr/printer.hpp"

namespace dc::expr {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

ex parse(const std::string& text, SymbolTable& symbols, const Limits& limits = {}) {
  return parse_expression(text, symbols, limits);
}

// The error a text produces, as "line:column: message".
std::string error_of(const std::string& text, const Limits& limits = {}, bool open = true) {
  SymbolTable symbols(open);
  symbols.declare("omega");
  try {
    (void)parse_expression(text, symbols, limits);
  } catch (const SourceError& e) {
    return std::to_string(e.position().line) + ":" + std::to_string(e.position().column) + ": " +
           e.what();
  }
  return "no error";
}

TEST(ExprParser, NumbersAreExactRationals) {
  SymbolTable s;
  EXPECT_TRUE(parse("1.5", s).is_equal(numeric(3, 2)));
  EXPECT_TRUE(parse("0.1 + 0.2", s).is_equal(numeric(3, 10)));
  EXPECT_TRUE(parse("2^3^2", s).is_equal(numeric(512)));  // right-associative: 2^(3^2)
  EXPECT_TRUE(parse("2^-1", s).is_equal(numeric(1, 2)));
  EXPECT_TRUE(parse("7/2*2", s).is_equal(numeric(7)));
  const ex big = parse("123456789012345678901234567890", s);
  EXPECT_TRUE(big.is_equal(numeric("123456789012345678901234567890")));
}

TEST(ExprParser, DegreesAndPiAreExact) {
  SymbolTable s;
  EXPECT_TRUE(parse("90deg", s).is_equal(GiNaC::Pi / 2));
  EXPECT_TRUE(parse("90°", s).is_equal(GiNaC::Pi / 2));
  EXPECT_TRUE(parse("22.5deg", s).is_equal(GiNaC::Pi / 8));
  EXPECT_TRUE(parse("π - pi", s).is_zero());
}

TEST(ExprParser, GreekLettersAreTheirNames) {
  SymbolTable s;
  const ex a = parse("ω + φ + ϕ + κ", s);
  const ex b = parse("omega + 2*phi + kappa", s);
  EXPECT_TRUE((a - b).is_zero());
  EXPECT_EQ(s.symbols().size(), 3u);
}

TEST(ExprParser, PrecedenceOfUnaryMinusAndPower) {
  SymbolTable s;
  const ex x = parse("x", s);
  EXPECT_TRUE(parse("-x^2", s).is_equal(-GiNaC::pow(x, 2)));
  EXPECT_TRUE(parse("(-x)^2", s).is_equal(GiNaC::pow(x, 2)));
  EXPECT_TRUE(parse("2*x^2/4", s).is_equal(GiNaC::pow(x, 2) / 2));
  EXPECT_TRUE(parse("x - x", s).is_zero());  // one table, one symbol
}

TEST(ExprParser, FunctionsBuildGiNaCFunctions) {
  SymbolTable s;
  const ex x = parse("x", s);
  EXPECT_TRUE(parse("sin(x)", s).is_equal(GiNaC::sin(x)));
  EXPECT_TRUE(parse("cos(x)", s).is_equal(GiNaC::cos(x)));
  EXPECT_TRUE(parse("tan(x)", s).is_equal(GiNaC::tan(x)));
  // GiNaC takes square factors out of roots of numbers itself.
  EXPECT_TRUE(parse("sqrt(8)", s).is_equal(GiNaC::pow(ex(8), ex(numeric(1, 2)))));
  EXPECT_TRUE(parse("sqrt(x)", s).is_equal(GiNaC::pow(x, ex(numeric(1, 2)))));
  EXPECT_TRUE(parse("sin(90deg)", s).is_equal(numeric(1)));
}

TEST(ExprParser, ErrorsCarryPositionsAndPlainMessages) {
  EXPECT_EQ(error_of("sin()"), "1:5: expected an expression, found ')'");
  EXPECT_EQ(error_of("sqrt()"), "1:6: expected an expression, found ')'");
  EXPECT_EQ(error_of("(x"), "1:1: '(' is never closed");
  EXPECT_EQ(error_of("x)"), "1:2: unmatched ')'");
  EXPECT_EQ(error_of("2x"), "1:2: expected an operator before 'x' (write '*' to multiply)");
  EXPECT_EQ(error_of("zeta(3)"), "1:1: unknown function 'zeta' (functions: sin, cos, tan, sqrt)");
  EXPECT_EQ(error_of("sin x"), "1:1: 'sin' needs an argument in parentheses, as in sin(x)");
  EXPECT_EQ(error_of("1 +"), "1:4: expected an expression, found the end of the expression");
  EXPECT_EQ(error_of(""), "1:1: expected an expression, found the end of the expression");
  EXPECT_EQ(error_of("3^(3/0)*x"), "1:5: division by zero");
  EXPECT_EQ(error_of("1/(x - x)"), "1:2: division by zero");
  EXPECT_EQ(error_of("sin(x, y)"), "1:6: unexpected character ',' (functions take one argument)");
  EXPECT_EQ(error_of("x # y"), "1:3: unexpected character '#'");
  EXPECT_EQ(error_of(".5"), "1:1: a number must start with a digit (write 0.5, not .5)");
  EXPECT_EQ(error_of("1."), "1:3: expected digits after the decimal point in '1.'");
  EXPECT_EQ(error_of("90 deg"), "1:4: 'deg' must follow its number directly, as in 90deg");
  EXPECT_EQ(error_of("deg"), "1:1: 'deg' must follow a number, as in 90deg");
  EXPECT_EQ(error_of("°"), "1:1: a degree sign must follow a number, as in 90°");
}

TEST(ExprParser, DomainErrorsArePositioned) {
  EXPECT_EQ(error_of("sqrt(-1)"), "1:1: square root of a negative number is not real");
  EXPECT_EQ(error_of("(-8)^(1/3)"), "1:5: a negative number to a fractional power is not real");
  EXPECT_EQ(error_of("0^0"), "1:2: 0^0 is undefined");
  EXPECT_EQ(error_of("0^-1"), "1:2: division by zero");
  EXPECT_EQ(error_of("1 + tan(90deg)"), "1:5: division by zero (a pole) here");
}

TEST(ExprParser, ColumnsCountCodePointsAndLinesCount) {
  EXPECT_EQ(error_of("ω + °"), "1:5: a degree sign must follow a number, as in 90°");
  EXPECT_EQ(error_of("x +\n  sin("),
            "2:7: expected an expression, found the end of the expression");
  EXPECT_EQ(error_of("x − y"), "1:3: unexpected character '−' (U+2212); write '-'");
  EXPECT_EQ(error_of("x · y"), "1:3: unexpected character '·' (U+00B7); write '*'");
}

TEST(ExprParser, RejectsInvalidUtf8AndNulBytes) {
  EXPECT_EQ(error_of("x + \xff"), "1:5: invalid UTF-8 byte 0xFF");
  EXPECT_EQ(error_of("x\xc3"), "1:2: invalid UTF-8 sequence starting with byte 0xC3");
  EXPECT_EQ(error_of("\xe0\x80\x80"), "1:1: invalid UTF-8 sequence starting with byte 0xE0");
  EXPECT_EQ(error_of(std::string("x +\0y", 5)), "1:4: unexpected NUL byte");
}

TEST(ExprParser, OriginShiftsPositionsIntoAFile) {
  SymbolTable s;
  try {
    (void)parse_expression("cos(omega) +", s, {}, SourcePosition{12, 9});
    FAIL() << "expected an error";
  } catch (const SourceError& e) {
    EXPECT_EQ(e.position(), (SourcePosition{12, 21}));
    EXPECT_EQ(format_error("paper.toml", e),
              "paper.toml:12:21: error: expected an expression, found the end of the expression");
  }
}

TEST(ExprParser, ClosedTableRejectsUnknownSymbols) {
  EXPECT_EQ(error_of("omega + phi", {}, false), "1:9: unknown symbol 'phi' (declared: omega)");
  EXPECT_EQ(error_of("omega", {}, false), "no error");
}

TEST(ExprParserLimits, NestingDepthAtAndOverTheLimit) {
  Limits limits;
  limits.max_depth = 256;
  const auto nested = [](std::size_t n) { return std::string(n, '(') + "x" + std::string(n, ')'); };
  EXPECT_EQ(error_of(nested(255), limits), "no error");
  EXPECT_EQ(error_of(nested(256), limits), "no error");
  EXPECT_EQ(error_of(nested(257), limits),
            "1:257: expression nested deeper than 256 levels (raise it with --max-depth)");
  // Far past the limit: a clean error, not a stack overflow.
  EXPECT_EQ(error_of(nested(10000), limits).substr(0, 6), "1:257:");
  EXPECT_EQ(error_of(nested(100000), limits).substr(0, 6), "1:257:");
  // Built with append, not operator+, which GCC 12 warns about wrongly
  // (-Warray-bounds) once <memory> is included first, as the precompiled
  // header does.
  const std::string minuses = std::string(300, '-').append("x");
  EXPECT_EQ(error_of(minuses, limits).substr(0, 6), "1:257:");
  limits.max_depth = 300;
  EXPECT_EQ(error_of(nested(257), limits), "no error");
}

TEST(ExprParserLimits, LiteralDigits) {
  Limits limits;
  EXPECT_EQ(error_of(std::string(1000, '7'), limits), "no error");
  EXPECT_EQ(error_of("x + " + std::string(1001, '7'), limits),
            "1:5: number literal has 1001 digits, over the limit of 1000 (raise it with "
            "--max-literal-digits)");
  limits.max_literal_digits = 2000;
  EXPECT_EQ(error_of(std::string(1001, '7'), limits), "no error");
}

TEST(ExprParserLimits, NumericExponent) {
  EXPECT_EQ(error_of("x^10000"), "no error");
  EXPECT_EQ(error_of("x^-10000"), "no error");
  EXPECT_EQ(error_of("x^10001"),
            "1:3: exponent 10001 is larger than the limit of 10000 (raise it with --max-exponent)");
  EXPECT_EQ(error_of("2^(2^30)"),
            "1:3: exponent 1073741824 is larger than the limit of 10000 (raise it with "
            "--max-exponent)");
}

TEST(ExprParserLimits, SizeOfComputedNumbers) {
  // (10^999)^10 has 9991 digits: fine. (10^999)^200 would have ~200,000.
  EXPECT_EQ(error_of("(10^999)^10"), "no error");
  EXPECT_EQ(error_of("(10^999*x)^200"),
            "1:11: this power makes a number of about 200000 digits, over the limit of 100000 "
            "(raise it with --max-number-digits)");
}

TEST(ExprParserLimits, ExpressionBytes) {
  Limits limits;
  limits.max_expression_bytes = 16;
  EXPECT_EQ(error_of("x + x + x + x + x", limits),
            "1:1: expression is 17 bytes, over the limit of 16 (raise it with "
            "--max-expression-bytes)");
  EXPECT_EQ(error_of("x + x + x + x + ", limits),
            "1:17: expected an expression, found the end of the expression");
}

}  // namespace
}  // namespace dc::expr

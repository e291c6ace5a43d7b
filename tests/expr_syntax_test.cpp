// The tree of what was written: it keeps the divisors and roots GiNaC
// evaluates away, at their source positions, and folds constants exactly.

#include <memory>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "expr/parser.hpp"
#include "expr/syntax.hpp"

namespace dc::expr {
namespace {

using Kind = SyntaxNode::Kind;

Parsed written(const std::string& text, SymbolTable& symbols, SourcePosition origin = {}) {
  return parse_written(text, symbols, {}, origin);
}

std::optional<cln::cl_RA> constant_of(const std::string& text) {
  SymbolTable symbols;
  return rational_constant(*written(text, symbols).syntax);
}

TEST(ExprSyntax, KeepsTheDivisorGiNaCCancels) {
  SymbolTable symbols;
  const Parsed p = written("a/a", symbols);
  EXPECT_TRUE(p.value.is_equal(1));  // GiNaC: a/a is 1, whatever a is
  const SyntaxNode& product = *p.syntax;
  ASSERT_EQ(product.kind, Kind::product);
  ASSERT_EQ(product.operands.size(), 2u);
  EXPECT_EQ(product.position, (SourcePosition{1, 1}));
  EXPECT_EQ(product.operands[0]->kind, Kind::symbol);
  const SyntaxNode& divisor = *product.operands[1];
  ASSERT_EQ(divisor.kind, Kind::reciprocal);
  EXPECT_EQ(divisor.position, (SourcePosition{1, 2}));  // at the '/'
  ASSERT_EQ(divisor.operands.size(), 1u);
  EXPECT_EQ(divisor.operands[0]->kind, Kind::symbol);
  EXPECT_EQ(divisor.operands[0]->position, (SourcePosition{1, 3}));
  EXPECT_TRUE(divisor.operands[0]->symbol.is_equal(*symbols.find("a")));
}

TEST(ExprSyntax, KeepsTheRootGiNaCSquaresAway) {
  SymbolTable symbols;
  const Parsed p = written("sqrt(a)^2", symbols);
  EXPECT_TRUE(p.value.is_equal(*symbols.find("a")));
  ASSERT_EQ(p.syntax->kind, Kind::power);
  ASSERT_EQ(p.syntax->operands.size(), 2u);
  const SyntaxNode& root = *p.syntax->operands[0];
  EXPECT_EQ(root.kind, Kind::sqrt);
  EXPECT_EQ(root.position, (SourcePosition{1, 1}));
  EXPECT_EQ(root.operands.at(0)->position, (SourcePosition{1, 6}));
  const SyntaxNode& exponent = *p.syntax->operands[1];
  EXPECT_EQ(exponent.kind, Kind::number);
  EXPECT_EQ(exponent.number, 2);
  EXPECT_EQ(exponent.position, (SourcePosition{1, 9}));
}

TEST(ExprSyntax, SubtractionIsANegatedTermAtItsSign) {
  SymbolTable symbols;
  const Parsed p = written("x - y", symbols);
  ASSERT_EQ(p.syntax->kind, Kind::sum);
  ASSERT_EQ(p.syntax->operands.size(), 2u);
  const SyntaxNode& negated = *p.syntax->operands[1];
  EXPECT_EQ(negated.kind, Kind::negate);
  EXPECT_EQ(negated.position, (SourcePosition{1, 3}));
  EXPECT_EQ(negated.operands.at(0)->position, (SourcePosition{1, 5}));
  // Each node holds GiNaC's value of its subtree.
  EXPECT_TRUE(negated.value.is_equal(-GiNaC::ex(*symbols.find("y"))));
}

TEST(ExprSyntax, PositionsCountCodePointsAndStartAtTheOrigin) {
  SymbolTable symbols;
  const Parsed p = written("ω + κ/κ", symbols);
  const SyntaxNode& product = *p.syntax->operands.at(1);
  EXPECT_EQ(product.position, (SourcePosition{1, 5}));
  EXPECT_EQ(product.operands.at(1)->position, (SourcePosition{1, 6}));
  const Parsed later = written("x +\n  y", symbols, {3, 10});
  EXPECT_EQ(later.syntax->operands.at(0)->position, (SourcePosition{3, 10}));
  EXPECT_EQ(later.syntax->operands.at(1)->position, (SourcePosition{4, 3}));
}

TEST(ExprSyntax, DegreesAreAnExactFractionOfPi) {
  SymbolTable symbols;
  const Parsed p = written("135deg", symbols);
  ASSERT_EQ(p.syntax->kind, Kind::product);
  ASSERT_EQ(p.syntax->operands.size(), 2u);
  EXPECT_EQ(p.syntax->operands[0]->number, cln::cl_RA(3) / 4);
  EXPECT_EQ(p.syntax->operands[1]->kind, Kind::pi);
}

TEST(ExprSyntax, RationalConstantsFoldExactly) {
  EXPECT_EQ(constant_of("(1/3 + 2)*3"), cln::cl_RA(7));
  EXPECT_EQ(constant_of("2^-2"), cln::cl_RA(1) / 4);
  EXPECT_EQ(constant_of("-(3/4)"), cln::cl_RA(-3) / 4);
  EXPECT_EQ(constant_of("1.25"), cln::cl_RA(5) / 4);
  // What is not a plain rational number has no constant value.
  for (const char* text : {"x - x", "4^(1/2)", "sqrt(4)", "sin(0)", "pi", "90deg", "x/x"})
    EXPECT_FALSE(constant_of(text).has_value()) << text;
}

TEST(ExprSyntax, RationalConstantRefusesUndefinedArithmetic) {
  const SourcePosition here{1, 1};
  const auto number = [&](long n) { return make_number(n, here, n); };
  EXPECT_FALSE(rational_constant(*make_node(Kind::reciprocal, {number(0)}, here, 0)).has_value());
  EXPECT_FALSE(
      rational_constant(*make_node(Kind::power, {number(0), number(-1)}, here, 0)).has_value());
  EXPECT_FALSE(
      rational_constant(*make_node(Kind::power, {number(0), number(0)}, here, 0)).has_value());
  EXPECT_EQ(rational_constant(*make_node(Kind::power, {number(0), number(3)}, here, 0)),
            cln::cl_RA(0));
  EXPECT_EQ(rational_constant(*make_node(Kind::reciprocal, {number(-4)}, here, 0)),
            cln::cl_RA(-1) / 4);
}

TEST(ExprSyntax, TreesReadOffGiNaCHaveNoPosition) {
  const GiNaC::symbol x("x"), y("y");
  const GiNaC::ex e = x / y + GiNaC::sin(x);
  const Parsed p = parsed_of(e);
  EXPECT_TRUE(p.value.is_equal(e));
  EXPECT_EQ(p.syntax->kind, Kind::sum);
  EXPECT_EQ(p.syntax->position, (SourcePosition{0, 0}));
  EXPECT_TRUE(p.syntax->value.is_equal(e));
  ASSERT_EQ(p.syntax->operands.size(), 2u);
  for (const auto& operand : p.syntax->operands) {
    EXPECT_TRUE(operand->kind == Kind::product || operand->kind == Kind::sin);
    EXPECT_EQ(operand->position, (SourcePosition{0, 0}));
  }
  EXPECT_EQ(syntax_of(GiNaC::Pi)->kind, Kind::pi);
  EXPECT_EQ(syntax_of(GiNaC::numeric(-7, 3))->number, cln::cl_RA(-7) / 3);
}

TEST(ExprSyntax, TreesReadOffGiNaCRefuseWhatTheSyntaxCannotHold) {
  const GiNaC::symbol x("x");
  EXPECT_THROW((void)syntax_of(GiNaC::numeric(0.5)), std::invalid_argument);
  EXPECT_THROW((void)syntax_of(x + GiNaC::I), std::invalid_argument);
  EXPECT_THROW((void)syntax_of(GiNaC::exp(x)), std::invalid_argument);
  EXPECT_THROW((void)syntax_of(GiNaC::atan(x)), std::invalid_argument);
  EXPECT_THROW((void)syntax_of(GiNaC::Euler * x), std::invalid_argument);
}

TEST(ExprSyntax, VeryDeepTreesAreFreedWithoutDeepRecursion) {
  const SourcePosition here{1, 1};
  SyntaxTree tree = make_number(1, here, 1);
  const std::weak_ptr<const SyntaxNode> leaf = tree;
  for (int i = 0; i < 200000; ++i) tree = make_node(Kind::negate, {tree}, here, 0);
  EXPECT_FALSE(leaf.expired());
  tree.reset();                 // would overflow the stack if freed recursively
  EXPECT_TRUE(leaf.expired());  // and the whole chain is gone
}

}  // namespace
}  // namespace dc::expr

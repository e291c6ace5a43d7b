// The symbol table: one GiNaC symbol per name, closed tables that refuse
// unknown names, declaration order, TeX spellings and the reserved names.

#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "expr/symbol_table.hpp"

namespace dc::expr {
namespace {

TEST(ExprSymbolTable, OneSymbolPerName) {
  SymbolTable table;
  const GiNaC::symbol first = table.declare("omega", "\\Omega");
  const GiNaC::symbol again = table.declare("omega", "\\varOmega");
  // GiNaC compares symbols by identity: only the same object makes x - x zero.
  EXPECT_TRUE((GiNaC::ex(first) - again).is_zero());
  EXPECT_TRUE((GiNaC::ex(first) - *table.lookup("omega")).is_zero());
  EXPECT_TRUE((GiNaC::ex(first) - *table.find("omega")).is_zero());
  EXPECT_EQ(table.symbols().size(), 1u);
  EXPECT_EQ(table.tex_of(first), "\\Omega");  // redeclaring keeps the first spelling
  // A symbol of the same name from elsewhere is another symbol.
  const GiNaC::symbol stranger("omega");
  EXPECT_FALSE((GiNaC::ex(first) - stranger).is_zero());
}

TEST(ExprSymbolTable, OpenTablesDeclareOnLookupClosedOnesRefuse) {
  SymbolTable open;
  EXPECT_TRUE(open.open());
  EXPECT_FALSE(open.find("x").has_value());  // find never declares
  EXPECT_TRUE(open.symbols().empty());
  ASSERT_TRUE(open.lookup("x").has_value());
  EXPECT_EQ(open.symbols().size(), 1u);
  EXPECT_EQ(open.symbols().front().get_name(), "x");

  SymbolTable closed(false);
  EXPECT_FALSE(closed.open());
  closed.declare("phi");
  EXPECT_FALSE(closed.lookup("kappa").has_value());
  EXPECT_EQ(closed.symbols().size(), 1u);
  EXPECT_TRUE(closed.lookup("phi").has_value());
  closed.set_open(true);
  EXPECT_TRUE(closed.lookup("kappa").has_value());
  EXPECT_EQ(closed.symbols().size(), 2u);
}

TEST(ExprSymbolTable, OrderIsDeclarationOrderAndStrangersSortLast) {
  SymbolTable table;
  const GiNaC::symbol kappa = table.declare("kappa");
  const GiNaC::symbol omega = table.declare("omega");
  const GiNaC::symbol phi = table.declare("phi");
  EXPECT_EQ(table.order_of(kappa), 0u);
  EXPECT_EQ(table.order_of(omega), 1u);
  EXPECT_EQ(table.order_of(phi), 2u);
  const GiNaC::symbol other_phi("phi");
  EXPECT_EQ(table.order_of(other_phi), std::numeric_limits<std::size_t>::max());
  EXPECT_EQ(table.order_of(GiNaC::symbol("unknown")), std::numeric_limits<std::size_t>::max());
  // A stranger's TeX is the default spelling of its name.
  EXPECT_EQ(table.tex_of(other_phi), "\\phi");
  ASSERT_EQ(table.symbols().size(), 3u);
  EXPECT_EQ(table.symbols()[1].get_name(), "omega");
}

TEST(ExprSymbolTable, DefaultTexNames) {
  EXPECT_EQ(default_tex_name("omega"), "\\omega");
  EXPECT_EQ(default_tex_name("phi"), "\\phi");
  EXPECT_EQ(default_tex_name("x"), "x");
  EXPECT_EQ(default_tex_name("t12"), "t_{12}");
  EXPECT_EQ(default_tex_name("phi1"), "\\phi_{1}");
  EXPECT_EQ(default_tex_name("ab"), "\\mathit{ab}");
  EXPECT_EQ(default_tex_name("Omega"), "\\mathit{Omega}");  // only lowercase names are Greek
  SymbolTable table;
  EXPECT_EQ(table.tex_of(table.declare("t2")), "t_{2}");
  EXPECT_EQ(table.tex_of(table.declare("kappa", "K")), "K");
}

TEST(ExprSymbolTable, GreekLettersByTheirNames) {
  EXPECT_EQ(greek_letter_name("ω"), "omega");
  EXPECT_EQ(greek_letter_name("φ"), "phi");
  EXPECT_EQ(greek_letter_name("ϕ"), "phi");  // the variant phi, U+03D5
  EXPECT_EQ(greek_letter_name("κ"), "kappa");
  EXPECT_EQ(greek_letter_name("α"), "alpha");
  // Pi is the constant, not a letter for a symbol.
  EXPECT_FALSE(greek_letter_name("π").has_value());
  EXPECT_FALSE(greek_letter_name("Ω").has_value());
  EXPECT_FALSE(greek_letter_name("w").has_value());
  EXPECT_FALSE(greek_letter_name("").has_value());
  EXPECT_FALSE(greek_letter_name("ωω").has_value());
}

TEST(ExprSymbolTable, ReservedNamesAreExactlyTheSyntaxWords) {
  for (const char* name : {"sin", "cos", "tan", "sqrt", "pi", "deg"})
    EXPECT_TRUE(is_reserved_name(name)) << name;
  for (const char* name : {"Sin", "sinh", "asin", "degree", "x", "omega", "", "pi2"})
    EXPECT_FALSE(is_reserved_name(name)) << name;
}

}  // namespace
}  // namespace dc::expr

// The matrix-product method's keys: matrices, products and their factors,
// the rotation matrix, the steps.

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

TEST(DerivationMatrixProductLoader, LoadsAMatrixProductFile) {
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

TEST(DerivationMatrixProductLoader, MatrixProductNamesAndShapesAreChecked) {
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

TEST(DerivationMatrixProductLoader, ProductFactorsAreMatricesOrEarlierProducts) {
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

}  // namespace
}  // namespace dc::derivation

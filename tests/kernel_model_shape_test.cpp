// The kernel's check of the model's shape (src/kernel/model_shape.cpp): every
// shipped file passes; each malformed part the loader never produces is a
// trig::InternalError naming it, never an out-of-range read.

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "derivation/loader.hpp"
#include "kernel/model_shape.hpp"
#include "support/test_support.hpp"
#include "trig/internal_error.hpp"

namespace dc::kernel::detail {
namespace {

using ::testing::HasSubstr;

derivation::Derivation load(const std::string& name) {
  return derivation::load_file(test::source_path("derivations/" + name));
}

const std::string spherical = "tewinkel-1963-spherical.toml";
const std::string products = "harris-1962-matrix-product.toml";
const std::string substitution = "harris-1962-substitution.toml";

// The message of the InternalError check_model_shape throws, or "" if none.
std::string malformation(const derivation::Derivation& d) {
  try {
    check_model_shape(d);
  } catch (const trig::InternalError& e) {
    return e.what();
  }
  return "";
}

TEST(KernelModelShape, EveryShippedFileIsWellFormed) {
  for (const auto& name :
       {spherical, products, substitution, std::string("zxz-euler-angles-spherical.toml")}) {
    EXPECT_NO_THROW(check_model_shape(load(name))) << name;
  }
}

TEST(KernelModelShape, ASphericalTargetOutsideTheMatrixIsMalformed) {
  derivation::Derivation d = load(spherical);
  d.spherical_steps[0].target.text = "a41";
  EXPECT_EQ(malformation(d),
            "the kernel was given a malformed model: step 'a31' target: 'a41' is not an entry of "
            "a 3x3 matrix");
  d.spherical_steps[0].target.text = "p11";  // a product's letter is not a_ij
  EXPECT_THAT(malformation(d), HasSubstr("'p11' is not an entry"));
  d.spherical_steps[0].target.text = "a1";
  EXPECT_THAT(malformation(d), HasSubstr("'a1' is not an entry"));
}

TEST(KernelModelShape, ATriangleNeedsThreeVertices) {
  derivation::Derivation d = load(spherical);
  d.spherical_steps[0].triangle.pop_back();
  EXPECT_THAT(malformation(d), HasSubstr("step 'a31' has a triangle of 2 vertices"));
}

TEST(KernelModelShape, AClaimNeedsItsPointsAndItsValue) {
  derivation::Derivation d = load(spherical);
  derivation::Claim& pole = d.spherical_steps[0].claims[0];
  ASSERT_EQ(pole.kind, derivation::Claim::Kind::pole);
  pole.points.resize(1);
  EXPECT_THAT(malformation(d), HasSubstr("step 'a31' has a claim with 1 points"));

  d = load(spherical);
  derivation::Claim& arc = d.spherical_steps[0].claims[1];
  ASSERT_EQ(arc.kind, derivation::Claim::Kind::arc);
  arc.points.push_back(arc.points[0]);
  EXPECT_THAT(malformation(d), HasSubstr("has a claim with 3 points"));
  arc.points.pop_back();
  arc.value.reset();
  EXPECT_THAT(malformation(d), HasSubstr("has a side or angle claim without a value"));
}

TEST(KernelModelShape, UnknownPointsAreNamed) {
  derivation::Derivation d = load(spherical);
  d.spherical_steps[0].arc[1].text = "w";
  EXPECT_THAT(malformation(d), HasSubstr("step 'a31' arc names the unknown point 'w'"));
  d = load(spherical);
  d.old_axes[2].text = "q";
  EXPECT_THAT(malformation(d), HasSubstr("the old axes names the unknown point 'q'"));
  d = load(spherical);
  d.points[3].angle.reset();
  EXPECT_THAT(malformation(d), HasSubstr("point 'y*'' is rotated by no angle"));
}

TEST(KernelModelShape, DerivesListsOnlyEntries) {
  derivation::Derivation d = load(spherical);
  d.derives.emplace(std::vector<derivation::Name>{{"a11", {}}, {"b12", {}}});
  EXPECT_THAT(malformation(d), HasSubstr("derives: 'b12' is not an entry of a 3x3 matrix"));
}

TEST(KernelModelShape, ProductsNeedKnownFactorsAxesAndProducts) {
  derivation::Derivation d = load(products);
  d.matrices[0].axis = 'w';
  EXPECT_THAT(malformation(d),
              HasSubstr("matrix '" + d.matrices[0].name.text + "' has no axis x, y or z"));
  d = load(products);
  d.products[0].factors[0].text = "nowhere";
  EXPECT_THAT(malformation(d), HasSubstr("product '" + d.products[0].name.text +
                                         "' has the unknown factor 'nowhere'"));
  d = load(products);
  d.product_steps[0].product.text = "nowhere";
  EXPECT_THAT(malformation(d), HasSubstr("is an entry of the unknown product 'nowhere'"));
  d = load(products);
  d.product_steps[0].target.text = "P11";  // not a lowercase letter
  EXPECT_THAT(malformation(d), HasSubstr("'P11' is not an entry"));
}

TEST(KernelModelShape, ASubstitutionDefinesACoordinateOfTheLastRotation) {
  derivation::Derivation d = load(substitution);
  d.substitution_steps[0].defines.text = "nowhere";
  EXPECT_THAT(malformation(d),
              HasSubstr("defines 'nowhere', not a coordinate of the last rotation"));
  d.rotations.clear();
  EXPECT_EQ(malformation(d),
            "the kernel was given a malformed model: a substitution without rotations");
}

}  // namespace
}  // namespace dc::kernel::detail

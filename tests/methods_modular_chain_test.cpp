// Tests of methods/modular_chain: named angles into a chain, and the modular
// test of the passive and the active matrix with the degree bound n.

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "methods/modular_chain.hpp"
#include "methods/rotation.hpp"

namespace dc::methods {
namespace {

TEST(AngleChain, TheSameNameIsTheSameAngleNumberedByFirstAppearance) {
  const AngleChain chain =
      angle_chain(parse_sequence("xyzx"), {"b", "a", "b", "c"}, Convention::extrinsic);
  EXPECT_EQ(chain.axes, parse_sequence("xyzx"));
  EXPECT_EQ(chain.angle_of, (std::vector<std::size_t>{0, 1, 0, 2}));
  EXPECT_EQ(chain.angle_count, 3u);
  EXPECT_EQ(chain.convention, Convention::extrinsic);
}

TEST(AngleChain, OneNamePerRotationIsNeeded) {
  EXPECT_THROW((void)angle_chain(parse_sequence("xyz"), {"a", "b"}, Convention::intrinsic),
               std::invalid_argument);
}

TEST(ChainOrthogonalModular, PassiveAndActiveHoldWithTheBoundOfTheChainLength) {
  const AngleChain chain =
      angle_chain(parse_sequence("xyzzyx"), default_angle_names(6), Convention::intrinsic);
  for (const bool active : {false, true}) {
    const ModularOrthogonality result =
        check_chain_orthogonal_modular(chain, active, ModularOptions{});
    EXPECT_TRUE(result.all_hold()) << active;
    ASSERT_EQ(result.claims.size(), 2u);
    EXPECT_EQ(result.claims[0].degree_bound, 24u);  // 4n for R*R^T - I
    EXPECT_EQ(result.claims[1].degree_bound, 36u);  // 6n for det(R) - 1
    EXPECT_EQ(result.claims[0].points_tested, 4);
  }
}

TEST(ChainOrthogonalModular, SameAsTheChainTestForThePassiveMatrix) {
  const AngleChain chain =
      angle_chain(parse_sequence("zxz"), {"a", "b", "a"}, Convention::intrinsic);
  ModularOptions options;
  options.seed = 7;
  options.points = 2;
  const auto ours = check_chain_orthogonal_modular(chain, false, options);
  const auto theirs = check_orthogonal_modular(chain, options);
  ASSERT_EQ(ours.claims.size(), theirs.claims.size());
  for (std::size_t k = 0; k < ours.claims.size(); ++k) {
    EXPECT_EQ(ours.claims[k].probability_exponent, theirs.claims[k].probability_exponent);
    EXPECT_EQ(ours.claims[k].degree_bound, theirs.claims[k].degree_bound);
  }
  EXPECT_EQ(ours.prime_bits, theirs.prime_bits);
}

}  // namespace
}  // namespace dc::methods

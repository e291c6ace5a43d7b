// The middle line of a step's equation chain (src/kernel/instance_rewrites.cpp):
// each shifted sine and cosine by its exact value, in printed order, each
// proved, and the rewritten instance proved equal to the instance.

#include <string>

#include <gtest/gtest.h>

#include "derivation/loader.hpp"
#include "kernel/instance_rewrites.hpp"
#include "support/test_support.hpp"

namespace dc::kernel::detail {
namespace {

class KernelInstanceRewrites : public ::testing::Test {
 protected:
  derivation::Derivation d =
      derivation::load_file(test::source_path("derivations/tewinkel-1963-spherical.toml"));
  trig::WorkPool pool;
  Context context{d, {}, pool};
  GiNaC::ex phi = *d.symbols->find("phi");
  GiNaC::ex kappa = *d.symbols->find("kappa");
  GiNaC::ex omega = *d.symbols->find("omega");
};

TEST_F(KernelInstanceRewrites, NothingShiftedGivesNoMiddleLine) {
  const InstanceRewrites r = rewrite_instance(context, GiNaC::cos(phi) * GiNaC::cos(kappa));
  EXPECT_TRUE(r.rewrites.empty());
  EXPECT_FALSE(r.rewritten);
}

TEST_F(KernelInstanceRewrites, AShiftedCosineIsReplacedByItsExactValue) {
  const GiNaC::ex instance = GiNaC::cos(phi) * GiNaC::cos(GiNaC::Pi / 2 + kappa);
  const InstanceRewrites r = rewrite_instance(context, instance);
  ASSERT_EQ(r.rewrites.size(), 1u);
  EXPECT_TRUE(r.rewrites[0].from.is_equal(GiNaC::cos(GiNaC::Pi / 2 + kappa)));
  EXPECT_TRUE(r.rewrites[0].to.is_equal(-GiNaC::sin(kappa))) << r.rewrites[0].to;
  EXPECT_EQ(r.rewrites[0].pi_multiple, cln::cl_RA(1) / 2);
  ASSERT_TRUE(r.rewritten);
  EXPECT_TRUE(r.rewritten->is_equal(-GiNaC::cos(phi) * GiNaC::sin(kappa))) << *r.rewritten;
  EXPECT_TRUE(context.decide(instance, *r.rewritten).proved());
}

TEST_F(KernelInstanceRewrites, SeveralShiftsComeOnceEachInPrintedOrder) {
  const GiNaC::ex shifted_omega = GiNaC::sin(GiNaC::Pi / 2 - omega);
  const GiNaC::ex shifted_phi = GiNaC::cos(GiNaC::Pi / 2 - phi);
  const GiNaC::ex instance =
      GiNaC::cos(kappa) * shifted_omega + GiNaC::sin(kappa) * shifted_omega * shifted_phi;
  const InstanceRewrites a = rewrite_instance(context, instance);
  const InstanceRewrites b = rewrite_instance(context, instance);
  ASSERT_EQ(a.rewrites.size(), 2u);
  ASSERT_EQ(b.rewrites.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_TRUE(a.rewrites[i].from.is_equal(b.rewrites[i].from));
  // Printed order: "cos(90deg - phi)" before "sin(90deg - omega)".
  EXPECT_TRUE(a.rewrites[0].from.is_equal(shifted_phi)) << a.rewrites[0].from;
  EXPECT_TRUE(a.rewrites[1].from.is_equal(shifted_omega)) << a.rewrites[1].from;
  ASSERT_TRUE(a.rewritten);
  EXPECT_FALSE(a.rewritten->has(GiNaC::Pi));
  EXPECT_TRUE(context.decide(instance, *a.rewritten).proved());
}

TEST_F(KernelInstanceRewrites, ARewriteDrawsNothingFromTheFilesPool) {
  const std::uint64_t before = pool.spent();
  (void)rewrite_instance(context, GiNaC::cos(GiNaC::Pi + phi));
  EXPECT_EQ(pool.spent(), before);
}

}  // namespace
}  // namespace dc::kernel::detail

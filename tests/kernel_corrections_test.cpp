// The slips of an angle and of a sum (src/kernel/corrections.cpp): candidate
// corrections, deterministic, never the value itself, without repeats.

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "kernel/corrections.hpp"
#include "trig/budget.hpp"
#include "trig/normal_form.hpp"

namespace dc::kernel::detail {
namespace {

using GiNaC::ex;

const GiNaC::symbol phi("phi"), kappa("kappa"), omega("omega");

bool contains(const std::vector<ex>& list, const ex& e) {
  return std::any_of(list.begin(), list.end(), [&](const ex& x) { return x.is_equal(e); });
}

bool has_no_repeats(const std::vector<ex>& list) {
  for (std::size_t i = 0; i < list.size(); ++i)
    for (std::size_t j = i + 1; j < list.size(); ++j)
      if (list[i].is_equal(list[j])) return false;
  return true;
}

TEST(KernelCorrections, TheSignOfTheVaryingPartComesFirst) {
  const ex value = GiNaC::Pi / 2 + phi;
  const std::vector<ex> slips = value_slips(value, {phi, kappa});
  ASSERT_FALSE(slips.empty());
  EXPECT_TRUE(slips.front().is_equal(GiNaC::Pi / 2 - phi)) << slips.front();
  // The supplement is the first slip again: listed once.
  EXPECT_TRUE(contains(slips, -phi));                   // the complement
  EXPECT_TRUE(contains(slips, phi));                    // a quarter turn dropped
  EXPECT_TRUE(contains(slips, GiNaC::Pi + phi));        // a quarter turn added
  EXPECT_TRUE(contains(slips, -GiNaC::Pi / 2 - phi));   // the sign of the whole
  EXPECT_TRUE(contains(slips, GiNaC::Pi / 2 + kappa));  // another angle
  EXPECT_TRUE(contains(slips, GiNaC::Pi / 2 - kappa));
  EXPECT_FALSE(contains(slips, value));
  EXPECT_TRUE(has_no_repeats(slips));
}

TEST(KernelCorrections, AnAngleNotInTheValueIsNotSwappedIn) {
  const std::vector<ex> slips = value_slips(phi, {phi, kappa, omega});
  EXPECT_TRUE(contains(slips, kappa));
  EXPECT_TRUE(contains(slips, omega));
  const std::vector<ex> alone = value_slips(phi, {phi});
  EXPECT_FALSE(contains(alone, kappa));
  EXPECT_TRUE(contains(alone, GiNaC::Pi / 2 - phi));
  EXPECT_TRUE(contains(alone, -phi));
  EXPECT_FALSE(contains(alone, phi));
}

TEST(KernelCorrections, TheOrderIsDeterministic) {
  const ex value = GiNaC::Pi - phi + kappa;
  const std::vector<ex> a = value_slips(value, {phi, kappa});
  const std::vector<ex> b = value_slips(value, {phi, kappa});
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].is_equal(b[i])) << i;
}

TEST(KernelCorrections, ANonLinearValueGetsOnlyTheWholeValueSlips) {
  const ex value = phi * kappa;
  const std::vector<ex> slips = value_slips(value, {});
  EXPECT_TRUE(contains(slips, GiNaC::Pi - phi * kappa));
  EXPECT_TRUE(contains(slips, -phi * kappa));
  EXPECT_FALSE(contains(slips, value));
  EXPECT_TRUE(has_no_repeats(slips));
}

TEST(KernelCorrections, SignSlipsFlipEachTermThenTheWhole) {
  const ex sum = GiNaC::sin(phi) * GiNaC::cos(kappa) + GiNaC::cos(phi) * GiNaC::sin(kappa);
  const std::vector<ex> slips = sign_slips(sum);
  ASSERT_EQ(slips.size(), 3u);
  EXPECT_TRUE(
      contains(slips, GiNaC::sin(phi) * GiNaC::cos(kappa) - GiNaC::cos(phi) * GiNaC::sin(kappa)));
  EXPECT_TRUE(
      contains(slips, -GiNaC::sin(phi) * GiNaC::cos(kappa) + GiNaC::cos(phi) * GiNaC::sin(kappa)));
  EXPECT_TRUE(slips.back().is_equal(-sum));
  // Each slip differs from the sum in value, by the normal form.
  for (const ex& s : slips) {
    trig::Budget budget;
    EXPECT_FALSE(trig::normal_form(s - sum, budget).numerator.is_zero()) << s;
  }
}

TEST(KernelCorrections, ASingleTermHasOnlyItsNegation) {
  const std::vector<ex> slips = sign_slips(GiNaC::cos(phi));
  ASSERT_EQ(slips.size(), 1u);
  EXPECT_TRUE(slips.front().is_equal(-GiNaC::cos(phi)));
  EXPECT_TRUE(sign_slips(ex(0)).empty());
}

}  // namespace
}  // namespace dc::kernel::detail

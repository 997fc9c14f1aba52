// sampled_roots (root_finding.h): sign changes, folds between two samples, the
// ends of a closed interval, and angle wraps that are not roots.

#include "analytic/root_finding.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"

namespace wiper::analytic {
namespace {

TEST(SampledRoots, FindsEverySignChange) {
  const auto roots = sampled_roots([](double x) { return std::sin(x); }, 0.5, 10.0, 100, 10.0, 1e-14);
  ASSERT_EQ(roots.size(), 3u);
  for (int k = 1; k <= 3; ++k) EXPECT_NEAR(roots[k - 1], k * kPi, 1e-12);
}

// Two roots 2e-5 apart, both between two samples 0.1 apart: no sign change
// is ever sampled, the dip of |f| gives them away.
TEST(SampledRoots, FindsAPairOfRootsBetweenTwoSamples) {
  const auto f = [](double x) { return (x - 0.43) * (x - 0.43) - 1e-10; };
  const auto roots = sampled_roots(f, 0.0, 1.0, 10, 10.0, 1e-15);
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_NEAR(roots[0], 0.43 - 1e-5, 1e-12);
  EXPECT_NEAR(roots[1], 0.43 + 1e-5, 1e-12);
  // A dip that stays above zero is no root.
  EXPECT_TRUE(sampled_roots([](double x) { return (x - 0.43) * (x - 0.43) + 1e-10; }, 0.0, 1.0, 10,
                            10.0, 1e-15)
                  .empty());
}

// A root at the very end of a closed interval is found; with open ends the
// ends are never evaluated.
TEST(SampledRoots, ClosedIntervalIncludesItsEnds) {
  const auto f = [](double x) { return x - 1.0; };
  const auto closed = sampled_roots(f, 0.0, 1.0, 8, 10.0, 1e-15, false);
  ASSERT_EQ(closed.size(), 1u);
  EXPECT_EQ(closed[0], 1.0);
  EXPECT_TRUE(sampled_roots(f, 0.0, 1.0, 8, 10.0, 1e-15, true).empty());
}

// The wrap of an angle from +pi to -pi is a jump, not a crossing.
TEST(SampledRoots, IgnoresJumpsLargerThanTheLimit) {
  const auto wrapped = [](double x) { return std::remainder(x, 2.0 * kPi); };
  const auto roots = sampled_roots(wrapped, 1.0, 8.0, 70, kPi, 1e-14);
  ASSERT_EQ(roots.size(), 1u);
  EXPECT_NEAR(roots[0], 2.0 * kPi, 1e-12);
}

}  // namespace
}  // namespace wiper::analytic

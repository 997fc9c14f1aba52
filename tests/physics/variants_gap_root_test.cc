// The closed-form instant a gap quadratic closes inside a bracket.
#include <gtest/gtest.h>

#include "physics/gap_root.h"

namespace wiper::physics {
namespace {

double gap(double c0, double c1, double c2, double tau) { return c0 + c1 * tau + c2 * tau * tau; }

TEST(VariantGapRoot, LinearGap) { EXPECT_DOUBLE_EQ(closing_root(0.5, -1.0, 0.0, 0.0, 1.0), 0.5); }

TEST(VariantGapRoot, PicksTheRootInsideTheBracket) {
  // (tau - 0.3)(tau - 2): positive before 0.3; the root 2 lies outside [0, 1].
  EXPECT_NEAR(closing_root(0.6, -2.3, 1.0, 0.0, 1.0), 0.3, 1e-15);
}

TEST(VariantGapRoot, AnImpactInsideThePreviousStep) {
  // 0.2 mm deep at the step's end, closing at 0.5 m/s under 9.81 m/s^2.
  const double c0 = -2e-4, c1 = -0.5, c2 = -4.905;
  const double tau = closing_root(c0, c1, c2, -1e-3, 0.0);
  EXPECT_GT(tau, -1e-3);
  EXPECT_LT(tau, 0.0);
  EXPECT_NEAR(gap(c0, c1, c2, tau), 0.0, 1e-18);
}

TEST(VariantGapRoot, UnbracketedGapsFallBackToTheEnds) {
  EXPECT_EQ(closing_root(-0.1, 0.0, 0.0, -1.0, 0.0), -1.0);  // closed all along: at tau_lo
  EXPECT_EQ(closing_root(0.1, 0.0, 0.0, -1.0, 0.0), 0.0);    // open all along: at tau_hi
}

}  // namespace
}  // namespace wiper::physics

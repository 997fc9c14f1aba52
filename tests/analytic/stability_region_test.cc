#include "analytic/stability_region.h"

#include <gtest/gtest.h>

#include "wedge_test_models.h"

#include <cmath>

#include "analytic/return_map.h"
#include "analytic/stability_figures.h"
#include "core/units.h"

namespace wiper::analytic {
namespace {

WedgeModel model_at(double theta_deg, double e) { return test::wiper_wedge(theta_deg, e); }

ScanSettings fine_scan() {
  ScanSettings settings;
  settings.samples = 1000;
  settings.max_amplitude = deg_to_rad(90.0);
  return settings;
}

// Section 6.5.1: "even for e = 0, the first period-one orbit is still
// theoretically stabilizable ... if the impacts occur with theta in [15, 40]
// deg". Measured: stable amplitudes exist from theta = 4 deg (a sliver just
// above the existence limit, 6e-5 deg wide at 4 deg, 0.05 deg at 15 deg) to
// theta = 39.8 deg; none at 40 deg and beyond.
TEST(StabilityRegion, ElasticLessWedgeIsStabilisableBetween15And40Degrees) {
  for (double theta = 15.0; theta <= 39.0; theta += 1.0) {
    const AmplitudeScan scan =
        stable_amplitudes(model_at(theta, 0.0), Actuation::kRotational, {1, 1}, fine_scan());
    EXPECT_FALSE(scan.stable.empty()) << "theta " << theta;
  }
  for (double theta : {40.0, 41.0, 45.0, 50.0, 60.0}) {
    const AmplitudeScan scan =
        stable_amplitudes(model_at(theta, 0.0), Actuation::kRotational, {1, 1}, fine_scan());
    EXPECT_TRUE(scan.stable.empty()) << "theta " << theta;
  }
}

// At each edge of a stable interval the spectral radius crosses 1: inside, all
// eigenvalues are within the unit circle; just outside, one is not.
TEST(StabilityRegion, EdgesAreWhereTheSpectralRadiusCrossesOne) {
  for (double e : {0.5, 0.7, 0.9}) {
    const WedgeModel model = model_at(40.0, e);
    const AmplitudeScan scan = stable_amplitudes(model, Actuation::kRotational, {1, 1}, fine_scan());
    ASSERT_EQ(scan.stable.size(), 1u) << "e " << e;
    const double high = scan.stable[0].high;
    const auto inside = orbit_spectrum_at(model, Actuation::kRotational, {1, 1}, high * (1 - 1e-6), 3.0);
    const auto outside = orbit_spectrum_at(model, Actuation::kRotational, {1, 1}, high * (1 + 1e-6), 3.0);
    ASSERT_TRUE(inside && outside);
    EXPECT_LT(inside->spectral_radius, 1.0);
    EXPECT_GT(outside->spectral_radius, 1.0);
    EXPECT_NEAR(inside->spectral_radius, 1.0, 1e-4);
  }
}

// Section 6.5: the frequency is a temporal scaling factor and does not change
// the stability region.
TEST(StabilityRegion, DoesNotDependOnTheFrequency) {
  const WedgeModel model = model_at(35.0, 0.6);
  const AmplitudeScan slow = stable_amplitudes(model, Actuation::kRotational, {1, 1}, fine_scan(), 2.0);
  const AmplitudeScan fast = stable_amplitudes(model, Actuation::kRotational, {1, 1}, fine_scan(), 12.0);
  ASSERT_EQ(slow.stable.size(), 1u);
  ASSERT_EQ(fast.stable.size(), 1u);
  EXPECT_NEAR(slow.minimum_amplitude, fast.minimum_amplitude, 1e-12);
  EXPECT_NEAR(slow.stable[0].low, fast.stable[0].low, 1e-9);
  EXPECT_NEAR(slow.stable[0].high, fast.stable[0].high, 1e-9);
}

// Fig. 6.6 and its text: in the square wedge the rotational stability interval
// matches the double bouncing ball's (6.43) (sqrt(2) A -> A R*) better as e
// grows, "the largest the coefficient of restitution, the smallest the
// vibration, and thus the more acceptable the small angle assumption".
TEST(StabilityRegion, SquareWedgeApproachesTheDoubleBallAsRestitutionGrows) {
  ScanSettings settings = fine_scan();
  settings.max_amplitude = deg_to_rad(60.0);
  // Measured relative mismatch of (low, high): e = 0.5: (0.19, 0.23);
  // 0.7: (0.055, 0.097); 0.9: (0.005, 0.011); 0.97: (4e-4, 9e-4).
  double previous_low = INFINITY, previous_high = INFINITY;
  for (double e : {0.5, 0.7, 0.9, 0.97}) {
    const auto rows = square_region({{1, 1}}, {e}, table_gravity(deg_to_rad(15.0)), settings);
    ASSERT_EQ(rows[0].rotational.stable.size(), 1u) << "e " << e;
    const AmplitudeInterval rotational = rows[0].rotational.stable[0];
    const AmplitudeInterval ball = rows[0].double_ball;
    const double low = std::abs(rotational.low - ball.low) / ball.low;
    const double high = std::abs(rotational.high - ball.high) / ball.high;
    EXPECT_LT(low, previous_low) << "e " << e;
    EXPECT_LT(high, previous_high) << "e " << e;
    // The rotational orbit is the less stable near the existence limit.
    EXPECT_GE(rotational.low, ball.low) << "e " << e;
    previous_low = low;
    previous_high = high;
  }
  EXPECT_LT(previous_low, 1e-3);
  EXPECT_LT(previous_high, 1e-2);
}

// Fig. 6.6(b) and Section 6.6.2: the (2,1) period-two orbit of the square wedge
// has no stable amplitude for e below about 0.7.
TEST(StabilityRegion, SquarePeriodTwoNeedsAHighRestitution) {
  ScanSettings settings = fine_scan();
  settings.max_amplitude = deg_to_rad(40.0);
  const double g = table_gravity(deg_to_rad(15.0));
  const auto low_e = square_region({{2, 1}}, {0.5, 0.6, 0.65}, g, settings);
  for (const auto& row : low_e) EXPECT_TRUE(row.rotational.stable.empty()) << "e " << row.e;
  const auto high_e = square_region({{2, 1}}, {0.8, 0.9}, g, settings);
  for (const auto& row : high_e) EXPECT_FALSE(row.rotational.stable.empty()) << "e " << row.e;
}

}  // namespace
}  // namespace wiper::analytic

// Period-two orbits at the edge of their existence: the phase relation (6.52)
// solved where its root lies next to the edge of the arccos domain, checked
// by iterating the map B~ itself (not the relation that produced the orbit).

#include <gtest/gtest.h>

#include <cmath>

#include "analytic/return_map.h"
#include "analytic/stability_region.h"
#include "analytic/wedge_map.h"
#include "analytic/wedge_orbits.h"
#include "core/parameter_error.h"
#include "core/units.h"
#include "wedge_test_models.h"

namespace wiper::analytic {
namespace {

constexpr double kOmega = 1.1 * kPi;
const OrbitLabel kTwoOne{2, 1};

// The largest relative change of B~^2 applied to the orbit's fixed point.
double return_residual(const WedgeModel& model, const SinusoidalOrbit& orbit) {
  const OrbitReturnMap map(model, orbit, 2);
  const auto result = map.apply(map.fixed_point());
  if (result.status != MapStatus::kOk) return INFINITY;
  return (result.x - map.fixed_point()).norm() / map.fixed_point().norm();
}

// Fig. 6.8's case at theta 42.5 deg, e 0.5, A 7.35 deg: an orbit with
// rho = 1.19458 whose right impact phase has cos = 0.99987, one sample of the
// rho grid from the domain's edge.
TEST(WedgeOrbitsEdge, PublishedCaseNextToTheDomainEdgeExistsAndIsStable) {
  const WedgeModel model = test::wiper_wedge(42.5, 0.5);
  const SinusoidalOrbit orbit =
      sinusoidal_orbit(model, Actuation::kRotational, kTwoOne, deg_to_rad(7.35), kOmega);
  EXPECT_NEAR(orbit.kinematics.rho, 1.19458, 1e-5);
  EXPECT_NEAR(std::cos(orbit.phase_right_rad), 0.99987, 1e-5);
  EXPECT_LT(return_residual(model, orbit), 1e-12);
  const Spectrum spectrum = orbit_spectrum(model, orbit);
  EXPECT_EQ(spectrum.verdict, Verdict::kExponentiallyStable) << spectrum.spectral_radius;
}

// The limit is where it says: just above it the orbit exists (and returns to
// itself under B~^2), just below it nothing does.
TEST(WedgeOrbitsEdge, ExistenceLimitSeparatesOrbitsFromNone) {
  const WedgeModel model = test::wiper_wedge(42.5, 0.5);
  const auto limit = phase_relation_existence_limit(model, Actuation::kRotational, kTwoOne, kOmega);
  ASSERT_TRUE(limit.has_value());
  const SinusoidalOrbit above = sinusoidal_orbit(model, Actuation::kRotational, kTwoOne,
                                                 limit->amplitude * (1 + 1e-7), kOmega);
  EXPECT_NEAR(above.kinematics.rho, limit->rho, 1e-4);
  // 1e-9 as in the sweep below: 1e-7 above the limit sin(phi) is 4e-4, and
  // the phases inherit rounding divided by it.
  EXPECT_LT(return_residual(model, above), 1e-9);
  EXPECT_THROW(sinusoidal_orbit(model, Actuation::kRotational, kTwoOne,
                                limit->amplitude * (1 - 1e-7), kOmega),
               ParameterError);
}

// The fine sweep: over theta at e = 0.5, every cell of a 0.002 deg amplitude
// grid in the first 0.1 deg above the existence limit holds an orbit that B~^2
// returns to itself. The sampled solver of before missed cells there.
TEST(WedgeOrbitsEdge, NoCellAboveTheExistenceLimitIsMissed) {
  int cells = 0;
  for (double theta = 38.0; theta <= 50.0 + 1e-9; theta += 0.5) {
    const WedgeModel model = test::wiper_wedge(theta, 0.5);
    const auto limit =
        phase_relation_existence_limit(model, Actuation::kRotational, kTwoOne, kOmega);
    ASSERT_TRUE(limit.has_value()) << "theta " << theta;
    const double limit_deg = rad_to_deg(limit->amplitude);
    for (double a = std::ceil(limit_deg / 0.002) * 0.002; a <= limit_deg + 0.1; a += 0.002) {
      if (a <= limit_deg) continue;
      ++cells;
      try {
        const SinusoidalOrbit orbit =
            sinusoidal_orbit(model, Actuation::kRotational, kTwoOne, deg_to_rad(a), kOmega);
        EXPECT_LT(return_residual(model, orbit), 1e-9) << "theta " << theta << " A " << a;
      } catch (const ParameterError& error) {
        ADD_FAILURE() << "theta " << theta << " A " << a << " (limit " << limit_deg
                      << "): " << error.what();
      }
    }
  }
  EXPECT_GT(cells, 1000);
}

// The region scan opens at the existence limit when the orbit is stable there.
TEST(WedgeOrbitsEdge, RegionScanStartsAtTheExistenceLimit) {
  const WedgeModel model = test::wiper_wedge(43.0, 0.5);
  ScanSettings settings;
  settings.max_amplitude = deg_to_rad(20.0);
  const AmplitudeScan scan = stable_amplitudes(model, Actuation::kRotational, kTwoOne, settings);
  const auto limit = phase_relation_existence_limit(model, Actuation::kRotational, kTwoOne, 3.0);
  ASSERT_TRUE(limit.has_value());
  EXPECT_NEAR(scan.minimum_amplitude, limit->amplitude, 1e-12);
  ASSERT_FALSE(scan.stable.empty());
  EXPECT_NEAR(scan.stable.front().low, limit->amplitude, 1e-9);
}

}  // namespace
}  // namespace wiper::analytic

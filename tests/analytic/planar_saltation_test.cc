// The exact planar return map's closed-form Jacobian (saltation matrices
// through the impacts, planar_saltation.h) against central differences of the
// map itself: at fixed points inside the exact region, on both sides of its
// edges, for one and two impacts per return, and away from any fixed point.

#include "analytic/planar_saltation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analytic/planar_orbit.h"
#include "analytic/planar_projection.h"
#include "analytic/wedge_orbits.h"
#include "core/units.h"
#include "wedge_test_models.h"

namespace wiper::analytic {
namespace {

constexpr double kOmega = 1.1 * kPi;

using test::wiper_planar;

struct Case {
  std::string name;
  PlanarModel model;
  OrbitLabel label;
  double amplitude_deg;
  double omega_radps;
  bool stable;  // the exact verdict, from the region's edges (docs/theory-notes.md)
};

// Differences at a relative step h carry a truncation error C h^2 and a
// rounding error ~ 1e-13 / h (the impact instants are found to 1e-13 s): at
// h = 1e-6 both are below 1e-9 of the Jacobian's size, and from h = 1e-3 to
// 1e-4 the error falls by 100 exactly when the closed form is the limit.
void expect_limit_of_differences(const PlanarReturnMap& map, const Eigen::Vector4d& x,
                                 const std::string& name) {
  const Eigen::Matrix4d closed = map.saltation_jacobian(x);
  ASSERT_TRUE(closed.allFinite()) << name;
  const double size = std::max(1.0, closed.cwiseAbs().maxCoeff());
  const auto error = [&](double h) {
    return (map.difference_jacobian(x, h) - closed).cwiseAbs().maxCoeff() / size;
  };
  EXPECT_LT(error(1e-6), 2e-9) << name;
  const double coarse = error(1e-3), fine = error(1e-4);
  EXPECT_GT(coarse, 1e-7) << name << ": the h^2 term should be visible at h = 1e-3";
  EXPECT_NEAR(fine / coarse, 0.01, 0.001) << name;
}

TEST(PlanarSaltation, IsTheLimitOfCentralDifferencesAtFixedPointsAndEdges) {
  const PlanarModel machine_40_05 = wiper_planar(40.0, 0.5, 0.10, 0.03, 100.0);
  const PlanarModel point_30_05 = wiper_planar(30.0, 0.5, 0.0, 0.0, 100.0);
  const Case cases[] = {
      {"machine, theta 40, e 0.7, A 9", wiper_planar(40.0, 0.7, 0.10, 0.03, 1.2), {1, 1}, 9.0, kOmega, true},
      {"point puck, period two, theta 43, e 0.5, A 7.6", wiper_planar(43.0, 0.5, 0.0, 0.0, 1.2), {2, 1}, 7.6,
       6.4, true},
      // Either side of the machine's upper edge at theta 40, e 0.5 (17.522 deg).
      {"machine, theta 40, e 0.5, A 17.5", machine_40_05, {1, 1}, 17.5, kOmega, true},
      {"machine, theta 40, e 0.5, A 17.55", machine_40_05, {1, 1}, 17.55, kOmega, false},
      // Either side of the point puck's lower edge at theta 30, e 0.5 (7.295 deg).
      {"point puck, theta 30, e 0.5, A 7.29", point_30_05, {1, 1}, 7.29, kOmega, false},
      {"point puck, theta 30, e 0.5, A 7.30", point_30_05, {1, 1}, 7.30, kOmega, true},
  };
  for (const Case& c : cases) {
    PlanarNewtonSettings by_differences;
    by_differences.jacobian = PlanarJacobian::kDifferences;
    const PlanarFixedPoint closed =
        planar_fixed_point(c.model, c.label, deg_to_rad(c.amplitude_deg), c.omega_radps);
    const PlanarFixedPoint differences = planar_fixed_point(
        c.model, c.label, deg_to_rad(c.amplitude_deg), c.omega_radps, std::nullopt, by_differences);
    const PlanarReturnMap map(c.model,
                              sinusoidal_orbit(wedge_model_of(c.model), Actuation::kRotational, c.label,
                                               deg_to_rad(c.amplitude_deg), c.omega_radps));
    expect_limit_of_differences(map, closed.x, c.name);
    // Both Newton solves land on the same orbit with the same verdict.
    EXPECT_LT((closed.x - differences.x).norm() / map.scale(), 1e-9) << c.name;
    EXPECT_NEAR(closed.spectrum.spectral_radius, differences.spectrum.spectral_radius, 1e-8) << c.name;
    EXPECT_EQ(closed.spectrum.spectral_radius < 1.0, c.stable)
        << c.name << ": radius " << closed.spectrum.spectral_radius;
    EXPECT_EQ(differences.spectrum.spectral_radius < 1.0, c.stable)
        << c.name << ": radius " << differences.spectrum.spectral_radius;
    // The default is the closed form.
    EXPECT_LT((closed.jacobian - map.saltation_jacobian(closed.x)).cwiseAbs().maxCoeff(), 1e-12)
        << c.name;
  }
}

// The closed form is the return map's derivative anywhere, not just on the
// orbit: 5% off the fixed point the puck's impacts are elsewhere on the arms.
TEST(PlanarSaltation, IsTheLimitOfCentralDifferencesAwayFromTheOrbit) {
  const PlanarModel model = wiper_planar(40.0, 0.7, 0.10, 0.03, 1.2);
  const PlanarReturnMap map(model, sinusoidal_orbit(wedge_model_of(model), Actuation::kRotational,
                                                    {1, 1}, deg_to_rad(9.0), kOmega));
  const Eigen::Vector4d off = map.map_fixed_point() + 0.05 * map.scale() * Eigen::Vector4d(1, -1, 0.5, 1);
  ASSERT_TRUE(map.apply(off).ok);
  expect_limit_of_differences(map, off, "5% off the orbit");
}

// The flight's Jacobian is exact: a perturbation (dp, dv) at the start is
// (dp + tau dv, dv) tau seconds later, whatever the gravity.
TEST(PlanarSaltation, FlightJacobianIsTheBallisticFlowsDerivative) {
  const PlanarModel model = wiper_planar(40.0, 0.7, 0.10, 0.03, 1.2);
  PlanarState start;
  start.position = {0.1, 0.8};
  start.velocity = {-1.0, 0.5};
  const double tau = 0.7, h = 1e-6;
  const ExtendedMatrix phi = flight_jacobian(tau);
  for (int j = 0; j < 4; ++j) {
    PlanarState plus = start, minus = start;
    (j < 2 ? plus.position[j] : plus.velocity[j - 2]) += h;
    (j < 2 ? minus.position[j] : minus.velocity[j - 2]) -= h;
    const PlanarState a = ballistic(model, plus, tau), b = ballistic(model, minus, tau);
    Eigen::Vector4d column;
    column << (a.position - b.position) / (2 * h), (a.velocity - b.velocity) / (2 * h);
    EXPECT_LT((column - phi.block<4, 1>(0, j)).norm(), 1e-8) << "column " << j;
  }
}

}  // namespace
}  // namespace wiper::analytic

#include "analytic/wedge_orbits.h"

#include <gtest/gtest.h>

#include "wedge_test_models.h"

#include <cmath>
#include <tuple>

#include "analytic/return_map.h"
#include "analytic/wedge_map.h"
#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::analytic {
namespace {

WedgeModel model_at(double theta_deg, double e) { return test::wiper_wedge(theta_deg, e); }

double relative_residual(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

// (6.54)-(6.58): the period-one orbit is a fixed point of its own map, for both
// actuations, several geometries and restitutions.
TEST(WedgeOrbits, PeriodOneIsAFixedPointOfItsMap) {
  for (Actuation actuation : {Actuation::kRotational, Actuation::kLinear}) {
    for (double theta : {20.0, 40.0, 45.0, 60.0}) {
      for (double e : {0.0, 0.5, 0.9}) {
        for (int m : {1, 2}) {
          const WedgeModel model = model_at(theta, e);
          const OrbitLabel label{2 * m - 1, m};
          const double omega = 1.1 * kPi;
          const double amplitude =
              1.5 * minimum_amplitude(model, actuation, label, omega);
          const SinusoidalOrbit orbit = sinusoidal_orbit(model, actuation, label, amplitude, omega);
          for (int steps : {1, 2}) {
            const OrbitReturnMap map(model, orbit, steps);
            const auto result = map.apply(map.fixed_point());
            ASSERT_EQ(result.status, MapStatus::kOk);
            EXPECT_LT(relative_residual(result.x, map.fixed_point()), 1e-10)
                << to_string(actuation) << " theta " << theta << " e " << e << " m " << m;
          }
        }
      }
    }
  }
}

// (6.46)-(6.53): period-two orbits, rho solved from the phase relation, are
// fixed points of B~^2; at 45 deg the solution is rho = 1 (Section 6.5.2).
TEST(WedgeOrbits, PeriodTwoIsAFixedPointOfTheDoubleMap) {
  for (auto [n, m] : {std::tuple{2, 1}, std::tuple{3, 1}, std::tuple{4, 2}}) {
    for (double theta : {40.0, 43.0, 45.0, 48.0}) {
      const WedgeModel model = model_at(theta, 0.7);
      const SinusoidalOrbit orbit = sinusoidal_orbit(model, Actuation::kRotational, {n, m},
                                                     deg_to_rad(12.0), 1.1 * kPi);
      if (theta == 45.0) {
        EXPECT_NEAR(orbit.kinematics.rho, 1.0, 1e-12);
      }
      const OrbitReturnMap map(model, orbit, 2);
      const auto result = map.apply(map.fixed_point());
      ASSERT_EQ(result.status, MapStatus::kOk);
      EXPECT_LT(relative_residual(result.x, map.fixed_point()), 1e-10)
          << "(" << n << "," << m << ") theta " << theta << " rho " << orbit.kinematics.rho;
    }
  }
}

// (6.58): below the physical minimum amplitude there is no orbit, and the
// refusal names the amplitude, its value and the minimum.
TEST(WedgeOrbits, RefusesAnAmplitudeBelowThePhysicalMinimum) {
  const WedgeModel model = model_at(40.0, 0.5);
  const double minimum = minimum_amplitude(model, Actuation::kRotational, {1, 1}, 3.0);
  // (6.58) at cos(phi*) = 1.
  EXPECT_NEAR(minimum, (1 - 0.5) / (1 + 0.5) * 2 * model.alpha() / kPi, 1e-15);
  try {
    sinusoidal_orbit(model, Actuation::kRotational, {1, 1}, 0.99 * minimum, 3.0);
    FAIL() << "accepted an amplitude below the minimum";
  } catch (const ParameterError& error) {
    EXPECT_EQ(error.name(), "amplitude_deg");
    EXPECT_NE(std::string(error.what()).find(format_number(rad_to_deg(minimum))), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace wiper::analytic

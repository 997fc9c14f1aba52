// The period-one constants and the sinusoid that wiper_feedback and
// wiper_mirror are built on, against their closed forms (6.55)-(6.58), (4.21)
// and (7.9).
#include "controllers/wiper_period_one.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::controllers {
namespace {

PlantConstants chapter7() {
  PlantConstants c;
  c.theta_rad = deg_to_rad(40.0);
  c.restitution = 0.7;
  c.g_mps2 = table_gravity(deg_to_rad(15.0));
  return c;
}

constexpr double kOmega = 1.1 * kPi;

TEST(WiperPeriodOne, GammaDynAmplitudeMatchesTheImpactAccelerationToEq421) {
  const PlantConstants c = chapter7();
  const double A = wiper_gamma_dyn_amplitude_rad(c);
  const WiperPeriodOne matched = wiper_period_one(c, kOmega, A);
  const WiperPeriodOne quoted = wiper_period_one(c, kOmega, deg_to_rad(9.0));
  std::printf("[measured] gamma_dyn = %.4f m/s^2; A = %.3f deg gives S_ddot* = %.4f m/s^2; "
              "A = 9 deg gives %.4f m/s^2 (%.2f gamma_dyn); minimum A %.3f deg\n",
              wiper_gamma_dyn(c), rad_to_deg(A), matched.impact_acceleration,
              quoted.impact_acceleration, quoted.impact_acceleration / wiper_gamma_dyn(c),
              rad_to_deg(wiper_minimum_amplitude_rad(c)));
  EXPECT_NEAR(matched.impact_acceleration, wiper_gamma_dyn(c), 1e-12);
  EXPECT_NEAR(wiper_gamma_dyn(c), -0.49 / 2.89 * c.g_mps2, 1e-12);
  // The quoted amplitude is far more negative (theory notes): 5.3 gamma_dyn.
  EXPECT_GT(quoted.impact_acceleration / wiper_gamma_dyn(c), 5.0);
  // gamma_dyn lies between the existence limit of (6.58) and 9 deg.
  EXPECT_GT(A, wiper_minimum_amplitude_rad(c));
  EXPECT_LT(A, deg_to_rad(9.0));
}

TEST(WiperPeriodOne, SinusoidMeetsItsImpactAtTheNominalAngleWithTheOrbitsRate) {
  const WiperPeriodOne orbit = wiper_period_one(chapter7(), kOmega, deg_to_rad(9.0));
  // (6.55), (6.57): the flight (6.5) of the symmetric orbit is pi/omega, and
  // its edge speed (6.24) is the sinusoid's rate at phi* (6.58).
  const double a2 = orbit.alpha * orbit.alpha, g = chapter7().g_mps2;
  EXPECT_NEAR(2.0 * a2 / (1.0 + a2) * orbit.Vn / g, orbit.flight_s, 1e-12);
  EXPECT_NEAR(orbit.mu_dot, orbit.amplitude_rad * kOmega * std::cos(orbit.phase_rad), 1e-12);
  const WiperSinusoid law{3.0, 1.2};
  const ArmSetpoint at = law.at(3.0, orbit);
  EXPECT_NEAR(at.position, 0.0, 1e-15);
  EXPECT_NEAR(at.velocity, 1.2 * orbit.mu_dot, 1e-12);  // (7.9): f mu_dot*
  EXPECT_LT(at.acceleration, 0.0);                        // decelerating into the wedge
  // (6.62): the right arm meets its impact at phi*/omega, the left half a period later.
  for (int arm = 0; arm < 2; ++arm) {
    const double t = (orbit.phase_rad + arm * kPi) / kOmega;
    const ArmSetpoint s = wiper_open_loop_sinusoid(arm, orbit).at(t, orbit);
    EXPECT_NEAR(s.position, 0.0, 1e-12);
    EXPECT_NEAR(s.velocity, orbit.mu_dot, 1e-12);
  }
}

TEST(WiperPeriodOne, AmplitudeBelowThePhysicalMinimumIsRefused) {
  try {
    wiper_period_one(chapter7(), kOmega, deg_to_rad(5.0));
    FAIL() << "5 deg is below the minimum of (6.58)";
  } catch (const ParameterError& error) {
    EXPECT_NE(std::string(error.what()).find(">= 5.40"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace wiper::controllers

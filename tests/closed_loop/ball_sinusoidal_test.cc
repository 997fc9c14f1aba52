// The sensorless sinusoid on the ball (3.7), (3.17) and on Wiper (6.62), (6.58).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analytic/plants.h"
#include "analytic/wedge_orbits.h"
#include "controllers/registry.h"
#include "core/units.h"
#include "closed_loop/closed_loop.h"

namespace wiper::closed_loop {
namespace {

std::string exact(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

ClosedLoopResult run(Plant& plant, const controllers::ControllerSpec& spec, int impacts) {
  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  const PlantConstants constants = plant.nominal_constants();
  auto controller = registry.create(spec, constants.kind);
  sensors::ImpactSensor sensor({}, constants.arm_count);
  ClosedLoopOptions options;
  options.max_impacts = impacts;
  options.duration_s = 10.0 * impacts;
  return run_closed_loop(plant, *controller, sensor, constants, options);
}

// Holmes's period-one orbit inside the stable window (3.17): a ball thrown 20 %
// too fast from the impact point converges to the impact phase phi* with
// cos(phi*) = pi (1-e) / ((1+e) Gamma) and to v* = pi g / omega, the paddle
// decelerating at impact (3.19).
TEST(SinusoidalBall, ConvergesToTheHolmesOrbit) {
  const double g = 9.81, e = 0.7, amplitude = 0.2, omega = 2 * kPi;
  const double gamma = amplitude * omega * omega / g;
  const double phi = std::acos(kPi * (1 - e) / ((1 + e) * gamma)), v_star = kPi * g / omega;
  analytic::BallPlantConfig config;
  config.model.g_mps2 = g;
  config.model.restitution = e;
  config.paddle_position_m = amplitude * std::sin(phi);
  config.ball_height_m = config.paddle_position_m + 1e-6;  // above the paddle, not on it by rounding
  config.ball_velocity_mps = 1.2 * v_star;
  analytic::BallPlant plant(config);
  controllers::ControllerSpec spec;
  spec.name = "sinusoidal";
  spec.parameters = {{"amplitude_m", exact(amplitude)}, {"omega_radps", exact(omega)},
                     {"phase_rad", "impact_at_t0"}};
  const ClosedLoopResult result = run(plant, spec, 150);
  ASSERT_EQ(result.outcome, RunOutcome::kCompleted) << result.reason;
  ASSERT_EQ(result.true_impacts.size(), 150u);
  const TrueImpact& first = result.true_impacts.front();
  const TrueImpact& last = result.true_impacts.back();
  // impact_at_t0: the sinusoid's phase is omega (t - t0) + phi*, t0 = 0.
  const double phase = std::remainder(omega * last.t_s + phi, 2 * kPi);
  const double v = last.normal_velocity_after + last.arm_velocity;
  const double acceleration = -amplitude * omega * omega * std::sin(phase);
  std::printf("[measured] Holmes orbit: k = 1 v/v* = %.4f; k = 150 phase %.8f (phi* %.8f), v/v* = %.8f, "
              "paddle acceleration %.4f m/s^2 (gamma_stat = %.4f, range (3.19) (%.4f, 0))\n",
              (first.normal_velocity_after + first.arm_velocity) / v_star, phase, phi, v / v_star,
              acceleration, -(1 + e * e) / ((1 + e) * (1 + e)) * g, -2 * (1 + e * e) / ((1 + e) * (1 + e)) * g);
  // The arm holds each tick's quadratic of the sinusoid: its rate at impact is
  // off by up to A omega^3 tick^2 / 2 = 2.5e-5 m/s, which shifts the orbit by ~2e-5.
  EXPECT_NEAR(phase, phi, 1e-4);
  EXPECT_NEAR(v / v_star, 1.0, 1e-4);
  EXPECT_GT(std::abs(first.normal_velocity_after + first.arm_velocity - v_star), 0.1 * v_star);
  EXPECT_LT(acceleration, 0.0);
  EXPECT_GT(acceleration, -2 * (1 + e * e) / ((1 + e) * (1 + e)) * g);
}

// Wiper on the rotational map: (6.62) with the phases of (6.58) puts each
// impact of the period-one orbit at mu = 0, the arms alternating, each arm
// moving into the wedge and decelerating there (theory notes' convention).
TEST(SinusoidalWiper, ImpactsAtMuZeroOnThePeriodOneOrbit) {
  const double amplitude = deg_to_rad(9.0), omega = 1.1 * kPi;
  analytic::WiperMapPlantConfig config;  // theta 40 deg, e 0.7, g = 9.81 sin 15 deg
  const analytic::SinusoidalOrbit orbit = analytic::sinusoidal_orbit(
      config.model, analytic::Actuation::kRotational, {1, 1}, amplitude, omega);
  config.start = analytic::orbit_state_right(orbit);
  analytic::WiperMapPlant plant(config);
  controllers::ControllerSpec spec;
  spec.name = "sinusoidal";
  spec.parameters = {{"amplitude_deg", "9"}, {"omega_radps", exact(omega)}};
  const ClosedLoopResult result = run(plant, spec, 100);
  ASSERT_EQ(result.outcome, RunOutcome::kCompleted) << result.reason;
  ASSERT_EQ(result.true_impacts.size(), 100u);
  double worst_mu = 0, worst_flight = 0, min_rate = 1e9;
  for (size_t k = 0; k < result.true_impacts.size(); ++k) {
    const TrueImpact& impact = result.true_impacts[k];
    EXPECT_EQ(impact.arm, (static_cast<int>(k) + 1) % 2) << "arms alternate, the left one first";
    worst_mu = std::max(worst_mu, std::abs(impact.arm_position));
    min_rate = std::min(min_rate, impact.arm_velocity);
    if (k > 0)
      worst_flight = std::max(worst_flight,
                              std::abs(impact.t_s - result.true_impacts[k - 1].t_s - kPi / omega));
  }
  const double alpha = std::tan(config.model.theta_rad), e = config.model.restitution;
  const double phi = std::acos((1 - e) / (1 + e) * 2 * alpha / (amplitude * kPi));  // (6.58)
  std::printf("[measured] Wiper period one: largest |mu| at impact %.2g rad, flight error %.2g s, "
              "slowest arm rate %.4f rad/s (A omega cos phi* = %.4f; phi* = %.4f rad, orbit %.4f)\n",
              worst_mu, worst_flight, min_rate, amplitude * omega * std::cos(phi), phi,
              orbit.phase_right_rad);
  // The arm holds each tick's quadratic of the sinusoid: O(A omega^3 tick^2) ~ 1e-6.
  EXPECT_LT(worst_mu, 1e-5);
  EXPECT_LT(worst_flight, 1e-5);
  EXPECT_NEAR(phi, orbit.phase_right_rad, 1e-12);  // (6.58) agrees with the analytic orbit
  EXPECT_NEAR(min_rate, amplitude * omega * std::cos(phi), 1e-5);
}

// The period-one orbit attracts: from a start 2 % off in Vn and R (the map's
// state after the first impact), the flights return to pi / omega.
TEST(SinusoidalWiper, PeriodOneOrbitAttractsAPerturbedStart) {
  const double omega = 1.1 * kPi;
  analytic::WiperMapPlantConfig config;
  const analytic::SinusoidalOrbit orbit = analytic::sinusoidal_orbit(
      config.model, analytic::Actuation::kRotational, {1, 1}, deg_to_rad(9.0), omega);
  config.start = analytic::orbit_state_right(orbit);
  config.start.Vn *= 1.02;
  config.start.R /= 1.02;
  analytic::WiperMapPlant plant(config);
  controllers::ControllerSpec spec;
  spec.name = "sinusoidal";
  spec.parameters = {{"amplitude_deg", "9"}, {"omega_radps", exact(omega)}};
  const ClosedLoopResult result = run(plant, spec, 120);
  ASSERT_EQ(result.outcome, RunOutcome::kCompleted) << result.reason;
  const auto& impacts = result.true_impacts;
  const auto flight_error = [&](size_t k) { return std::abs(impacts[k].t_s - impacts[k - 1].t_s - kPi / omega); };
  std::printf("[measured] Wiper from a 2 %% perturbation: flight error %.2e s at k = 2, %.2e s at k = 120, "
              "|mu| at k = 120: %.2e rad\n", flight_error(1), flight_error(119), std::abs(impacts[119].arm_position));
  EXPECT_GT(flight_error(1), 1e-2);
  EXPECT_LT(flight_error(119), 1e-4);
}

}  // namespace
}  // namespace wiper::closed_loop

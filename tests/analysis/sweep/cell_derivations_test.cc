// Derived cell values: the frequency of (6.57) and the throw from the apex of
// the period-one orbit, checked against the orbit itself.
#include "analysis/sweep/cell_derivations.h"

#include <gtest/gtest.h>

#include <cmath>

#include "analytic/wedge_orbits.h"
#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::sweep {
namespace {

scenario::Scenario physics_cell(double theta_deg, double amplitude_deg) {
  scenario::Scenario s;
  s.plant.kind = PlantKind::kWiper;
  s.plant.backend = scenario::Backend::kPhysics;
  s.plant.theta_rad = deg_to_rad(theta_deg);
  s.plant.restitution = 0.5;
  s.plant.g_mps2 = 9.81 * std::sin(deg_to_rad(15));
  s.plant.pivot_separation_m = 0.1;
  s.plant.puck_radius_m = 0.03;
  s.plant.arm_length_m = 1.2;
  s.controller.name = "sinusoidal";
  s.controller.parameters = {{"amplitude_deg", format_number(amplitude_deg)}, {"omega_radps", "4"}, {"m", "1"}};
  return s;
}

double value(const KeyValues& values, const std::string& key) {
  for (const auto& [k, text] : values)
    if (k == key) return std::stod(text);
  return NAN;
}

TEST(CellDerivations, FrequencyPutsTheImpactsAtTheDistance) {
  for (double theta_deg : {25.0, 40.0, 55.0}) {
    const double theta = deg_to_rad(theta_deg), g = 2.539;
    const double omega = omega_for_impact_distance(theta, g, 1, 0.7);
    analytic::WedgeModel model{theta, 0.5, g};
    const auto kinematics = analytic::orbit_kinematics(model, {1, 1}, omega);
    EXPECT_NEAR(kinematics.R * std::cos(theta), 0.7, 1e-12) << theta_deg;  // R is scaled (6.2)
  }
}

TEST(CellDerivations, ThrowFromTheApexWithTheArmsInPhase) {
  Derivations derive;
  derive.omega_for_impact_distance_m = 0.7;
  derive.throw_at_orbit_apex = true;
  const scenario::Scenario s = physics_cell(40, 12);
  const KeyValues values = derived_values(derive, s);
  const double omega = value(values, "controller.parameters.omega_radps");
  EXPECT_NEAR(omega, 4.0734, 1e-4);
  // The apex of a symmetric orbit: on the axis, moving horizontally (to the left arm).
  const auto position = values[2].second, velocity = values[3].second;
  EXPECT_EQ(values[2].first, "initial.throw.position_m");
  const double x = std::stod(position.substr(1)), y = std::stod(position.substr(position.find(',') + 1));
  const double vx = std::stod(velocity.substr(1)), vy = std::stod(velocity.substr(velocity.find(',') + 1));
  EXPECT_NEAR(x, 0.0, 1e-12);
  EXPECT_NEAR(vy, 0.0, 1e-12);
  EXPECT_LT(vx, 0.0);
  EXPECT_GT(y, 0.7 * std::cos(deg_to_rad(40)));  // above the impact points
  // At t = 0 the sinusoid's phase is the orbit's at the apex: the right
  // impact's phase plus half the flight.
  analytic::WedgeModel model{s.plant.theta_rad, 0.5, s.plant.g_mps2};
  const auto orbit = analytic::sinusoidal_orbit(model, analytic::Actuation::kRotational, {1, 1}, deg_to_rad(12), omega);
  const double expected = std::fmod(orbit.phase_right_rad + omega * 0.5 * orbit.kinematics.flight_right_s, 2 * kPi);
  EXPECT_NEAR(value(values, "controller.parameters.phase_rad"), expected, 1e-12);
}

TEST(CellDerivations, NoOrbitBelowTheMinimumAmplitude) {
  Derivations derive;
  derive.throw_at_orbit_apex = true;
  EXPECT_THROW(derived_values(derive, physics_cell(40, 2)), ParameterError);
  scenario::Scenario ball = physics_cell(40, 12);
  ball.plant.kind = PlantKind::kBall;
  EXPECT_THROW(derived_values(derive, ball), ParameterError);
  EXPECT_TRUE(derived_values(Derivations{}, ball).empty());  // nothing asked, nothing checked
}

}  // namespace
}  // namespace wiper::sweep

// Derived cell values: the frequency of (6.57) and of (6.51), the throw from
// the apex of the period-one orbit, the phases (6.53) of the orbit a cell
// starts on and the lever-exact pivots, checked against the orbits themselves.
#include "analysis/sweep/cell_derivations.h"

#include <gtest/gtest.h>

#include <cmath>

#include "analytic/wedge_orbits.h"
#include "core/parameter_error.h"
#include "core/units.h"
#include "scenario/scenario_error.h"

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

// The lab's period-two point of scenarios/wiper_period_two_open_loop.yaml.
scenario::Scenario period_two_cell() {
  scenario::Scenario s = physics_cell(43, 7.45);
  s.plant.backend = scenario::Backend::kMap;
  s.initial.kind = scenario::InitialKind::kOrbit;
  s.initial.n = 2;
  s.initial.m = 1;
  return s;
}

TEST(CellDerivations, FrequencyPutsAnyOrbitsImpactsAtTheDistance) {
  const scenario::Scenario s = period_two_cell();
  const analytic::WedgeModel model = scenario::wedge_model(s.plant);
  for (const analytic::OrbitLabel label : {analytic::OrbitLabel{1, 1}, analytic::OrbitLabel{3, 2}, analytic::OrbitLabel{2, 1}}) {
    const double omega = omega_for_impact_distance(model, label, deg_to_rad(12), 0.8);
    const auto orbit = analytic::sinusoidal_orbit(model, analytic::Actuation::kRotational, label, deg_to_rad(12), omega);
    EXPECT_NEAR(orbit.kinematics.R * std::cos(s.plant.theta_rad), 0.8, 1e-12) << label.n << label.m;
    if (label.is_period_one()) {  // (6.51) agrees with (6.57)
      EXPECT_DOUBLE_EQ(omega, omega_for_impact_distance(s.plant.theta_rad, s.plant.g_mps2, label.m, 0.8));
    }
  }
}

TEST(CellDerivations, PhasesOfThePeriodTwoOrbitTheCellStartsOn) {
  Derivations derive;
  derive.omega_for_impact_distance_m = 0.8;
  derive.orbit_phases = true;
  const KeyValues values = derived_values(derive, period_two_cell());
  ASSERT_EQ(values.size(), 3u);
  // The bundled scenario's omega, 6.4 rad/s, puts the impacts 0.796 m from
  // the vertex; R scales as 1 / omega^2. Its phases come from
  // `wiper analytic fixed-point --n 2 --m 1 --amplitude-deg 7.45 --theta-deg 43 --e 0.5`
  // and do not depend on omega (6.53).
  EXPECT_NEAR(value(values, "controller.parameters.omega_radps"), 6.4 * std::sqrt(0.796 / 0.8), 2e-3);  // 0.796 is rounded
  EXPECT_NEAR(value(values, "controller.parameters.phase_right_deg"), 2.337965995178639, 1e-9);
  EXPECT_NEAR(value(values, "controller.parameters.phase_left_deg"), -147.08367558505617, 1e-9);
}

TEST(CellDerivations, PhasesNeedAnOrbitStartAndAnOrbitThatExists) {
  Derivations derive;
  derive.orbit_phases = true;
  scenario::Scenario thrown = period_two_cell();
  thrown.initial.kind = scenario::InitialKind::kThrow;
  EXPECT_THROW(derived_values(derive, thrown), scenario::ScenarioError);  // the sweep file's fault
  scenario::Scenario low = period_two_cell();
  low.controller.parameters["amplitude_deg"] = "7.35";  // below the orbit's minimum, 7.394 deg
  EXPECT_THROW(derived_values(derive, low), ParameterError);  // the cell's: refused
}

TEST(CellDerivations, LeverExactPivotsAndTheApexThrowBetweenThem) {
  Derivations derive;
  derive.lever_exact_pivots = true;
  derive.throw_at_orbit_apex = true;
  const scenario::Scenario s = physics_cell(40, 12);
  const KeyValues values = derived_values(derive, s);
  ASSERT_FALSE(values.empty());
  EXPECT_EQ(values[0].first, "plant.pivot_separation_m");
  EXPECT_NEAR(value(values, "plant.pivot_separation_m"), 2 * 0.03 * std::cos(deg_to_rad(40)), 1e-15);
  // The apex sits above the virtual vertex, which moves with the pivots.
  Derivations machine = derive;
  machine.lever_exact_pivots = false;
  const KeyValues at_machine = derived_values(machine, s);
  EXPECT_NE(values[2].second, at_machine[1].second);
}

}  // namespace
}  // namespace wiper::sweep

#include "analysis/sweep/cell_derivations.h"

#include <cmath>

#include "analytic/planar_model.h"
#include "analytic/planar_projection.h"
#include "analytic/wedge_orbits.h"
#include "core/parameter_error.h"
#include "core/units.h"
#include "scenario/scenario_error.h"

namespace wiper::sweep {

namespace {

double parameter(const scenario::Scenario& s, const std::string& name) {
  const auto found = s.controller.parameters.find(name);
  if (found == s.controller.parameters.end())
    throw ParameterError("derive", "controller.parameters." + name + " missing",
                         "the sinusoidal controller's " + name);
  return std::stod(found->second);
}

std::string pair_text(double a, double b) {
  std::string text = "[";
  return text.append(format_number(a)).append(", ").append(format_number(b)).append("]");
}

// The throw at the apex of the right-to-left flight and the sinusoid's phase at t = 0.
KeyValues apex_throw(const scenario::Scenario& s, double omega, double speed_scale) {
  const int m = static_cast<int>(parameter(s, "m"));
  const double amplitude = deg_to_rad(parameter(s, "amplitude_deg"));
  const analytic::WedgeModel model = scenario::wedge_model(s.plant);
  const analytic::SinusoidalOrbit orbit = analytic::sinusoidal_orbit(
      model, analytic::Actuation::kRotational, {2 * m - 1, m}, amplitude, omega);
  const analytic::WedgeMapState right = analytic::orbit_state_right(orbit);
  analytic::PlanarModel planar;
  planar.geometry = {s.plant.theta_rad, s.plant.pivot_separation_m, s.plant.arm_length_m, s.plant.puck_radius_m};
  planar.restitution = s.plant.restitution;
  planar.g_mps2 = s.plant.g_mps2;
  // The centre just after the right impact, the arm at mu = 0 (planar_projection.h).
  const analytic::EdgePose pose = analytic::nominal_pose(planar.geometry, Edge::kRight);
  const double c = std::cos(s.plant.theta_rad), sn = std::sin(s.plant.theta_rad);
  analytic::PlanarState after;
  after.t_s = right.t_s;
  after.position = analytic::virtual_vertex(planar.geometry) + right.R * c * pose.direction;
  after.velocity = right.Vr * c * pose.direction + right.Vn * sn * pose.normal;
  after.last_edge = Edge::kRight;
  // A period-one orbit is symmetric: its apex is halfway through the flight.
  const double apex_time = right.t_s + 0.5 * orbit.kinematics.flight_right_s;
  const analytic::PlanarState apex = analytic::ballistic(planar, after, apex_time);
  // The sinusoid runs on omega t + phi0 from t = 0; the orbit's on omega t.
  const double phase = std::fmod(omega * apex_time, 2.0 * kPi);
  return {{"initial", "~"},
          {"initial.throw.position_m", pair_text(apex.position.x(), apex.position.y())},
          {"initial.throw.velocity_mps",
           pair_text(speed_scale * apex.velocity.x(), speed_scale * apex.velocity.y())},
          {"controller.parameters.phase_rad", format_number(phase)}};
}

}  // namespace

double omega_for_impact_distance(double theta_rad, double g_mps2, int m, double distance_m) {
  const double alpha2 = std::tan(theta_rad) * std::tan(theta_rad);
  const double scaled_R = distance_m / std::cos(theta_rad);  // R is scaled by 1/cos(theta) (6.2)
  return (2 * m - 1) * kPi * std::sqrt((1.0 + alpha2) * g_mps2 / (4.0 * alpha2 * scaled_R));  // (6.57)
}

double omega_for_impact_distance(const analytic::WedgeModel& model, analytic::OrbitLabel label,
                                 double amplitude_rad, double distance_m) {
  if (label.is_period_one())
    return omega_for_impact_distance(model.theta_rad, model.g_mps2, label.m, distance_m);
  // (6.51): the orbit's shape does not depend on omega, and R scales as
  // 1 / omega^2; so one orbit at omega = 1 gives the frequency for any R.
  const analytic::SinusoidalOrbit unit =
      analytic::sinusoidal_orbit(model, analytic::Actuation::kRotational, label, amplitude_rad, 1.0);
  const double scaled_R = distance_m / std::cos(model.theta_rad);
  return std::sqrt(unit.kinematics.R / scaled_R);
}

KeyValues derived_values(const Derivations& derive, const scenario::Scenario& s) {
  KeyValues values;
  if (derive.omega_for_impact_distance_m <= 0 && !derive.throw_at_orbit_apex && !derive.orbit_phases &&
      !derive.lever_exact_pivots)
    return values;
  if (s.plant.kind != PlantKind::kWiper || s.controller.name != "sinusoidal")
    throw ParameterError("derive", std::string("plant ").append(to_string(s.plant.kind)).append(", controller ").append(s.controller.name),
                         "a wiper plant with the sinusoidal controller");
  if (derive.orbit_phases && s.initial.kind != scenario::InitialKind::kOrbit)
    throw scenario::ScenarioError(derive.where, "derive.orbit_phases", "a cell that starts from a throw",
                                  "initial.orbit: {n, m}, the orbit whose phases the arms take");
  // The orbit the cell aims at: the one it starts on, or the sinusoid's period-one.
  const int m = static_cast<int>(parameter(s, "m"));
  const analytic::OrbitLabel label = derive.orbit_phases ? analytic::OrbitLabel{s.initial.n, s.initial.m}
                                                         : analytic::OrbitLabel{2 * m - 1, m};
  scenario::Scenario cell = s;
  if (derive.lever_exact_pivots) {
    // First: the apex throw's position depends on where the pivots are.
    cell.plant.pivot_separation_m = 2.0 * s.plant.puck_radius_m * std::cos(s.plant.theta_rad);
    values.emplace_back("plant.pivot_separation_m", format_number(cell.plant.pivot_separation_m));
  }
  const analytic::WedgeModel model = scenario::wedge_model(cell.plant);
  const double amplitude = deg_to_rad(parameter(s, "amplitude_deg"));
  double omega = parameter(s, "omega_radps");
  if (derive.omega_for_impact_distance_m > 0) {
    omega = omega_for_impact_distance(model, label, amplitude, derive.omega_for_impact_distance_m);
    values.emplace_back("controller.parameters.omega_radps", format_number(omega));
  }
  if (derive.throw_at_orbit_apex) {
    const KeyValues thrown = apex_throw(cell, omega, derive.throw_speed_scale);
    values.insert(values.end(), thrown.begin(), thrown.end());
  }
  if (derive.orbit_phases) {
    // (6.53); only their sines enter the sinusoid, so they are wrapped to (-180, 180].
    const analytic::SinusoidalOrbit orbit =
        analytic::sinusoidal_orbit(model, analytic::Actuation::kRotational, label, amplitude, omega);
    values.emplace_back("controller.parameters.phase_right_deg",
                        format_number(rad_to_deg(std::remainder(orbit.phase_right_rad, 2.0 * kPi))));
    values.emplace_back("controller.parameters.phase_left_deg",
                        format_number(rad_to_deg(std::remainder(orbit.phase_left_rad, 2.0 * kPi))));
  }
  return values;
}

}  // namespace wiper::sweep

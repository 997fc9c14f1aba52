#include "analysis/sweep/cell_derivations.h"

#include <cmath>

#include "analytic/planar_model.h"
#include "analytic/planar_projection.h"
#include "analytic/wedge_orbits.h"
#include "core/parameter_error.h"
#include "core/units.h"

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

KeyValues derived_values(const Derivations& derive, const scenario::Scenario& s) {
  KeyValues values;
  if (derive.omega_for_impact_distance_m <= 0 && !derive.throw_at_orbit_apex) return values;
  if (s.plant.kind != PlantKind::kWiper || s.controller.name != "sinusoidal")
    throw ParameterError("derive", std::string("plant ").append(to_string(s.plant.kind)).append(", controller ").append(s.controller.name),
                         "a wiper plant with the sinusoidal controller");
  double omega = parameter(s, "omega_radps");
  if (derive.omega_for_impact_distance_m > 0) {
    omega = omega_for_impact_distance(s.plant.theta_rad, s.plant.g_mps2, static_cast<int>(parameter(s, "m")),
                                      derive.omega_for_impact_distance_m);
    values.emplace_back("controller.parameters.omega_radps", format_number(omega));
  }
  if (derive.throw_at_orbit_apex) {
    const KeyValues thrown = apex_throw(s, omega, derive.throw_speed_scale);
    values.insert(values.end(), thrown.begin(), thrown.end());
  }
  return values;
}

}  // namespace wiper::sweep

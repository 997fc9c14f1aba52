#include "runner/steady_state.h"

#include <cmath>
#include <exception>
#include <optional>

#include "analytic/ball_orbits.h"
#include "analytic/planar_model.h"
#include "analytic/planar_projection.h"
#include "analytic/wedge_orbits.h"
#include "core/statistics.h"
#include "core/units.h"

namespace wiper::runner {

namespace {

std::optional<double> parameter(const scenario::Scenario& s, const std::string& name) {
  const auto found = s.controller.parameters.find(name);
  if (found == s.controller.parameters.end()) return std::nullopt;
  try {
    return std::stod(found->second);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// The angle wrapped to [0, 2 pi).
double wrapped(double angle) {
  const double w = std::fmod(angle, 2.0 * kPi);
  return w < 0 ? w + 2.0 * kPi : w;
}

// The distance from the pivot of the contact point of a puck whose centre is at
// scaled distance R from the virtual vertex (planar_projection.h), arms at rest.
double contact_from_pivot(const scenario::PlantSpec& plant, Edge edge, double R) {
  if (plant.backend == scenario::Backend::kMap) return R * std::cos(plant.theta_rad);
  const analytic::PlanarGeometry geometry = scenario::planar_model(plant).geometry;
  const analytic::EdgePose pose = analytic::nominal_pose(geometry, edge);
  const Eigen::Vector2d centre = analytic::virtual_vertex(geometry) + R * std::cos(plant.theta_rad) * pose.direction;
  const Eigen::Vector2d contact = centre - geometry.puck_radius_m * pose.normal;
  return (contact - pose.pivot).dot(pose.direction);
}

void predict(const scenario::Scenario& s, SteadyState& steady) {
  const std::optional<double> omega = parameter(s, "omega_radps");
  if (!omega) return;
  try {
    if (s.plant.kind == PlantKind::kWiper) {
      const std::optional<double> amplitude = parameter(s, "amplitude_deg");
      if (!amplitude) return;
      const analytic::SinusoidalOrbit orbit =
          analytic::sinusoidal_orbit(scenario::wedge_model(s.plant), analytic::Actuation::kRotational,
                                     {s.initial.n, s.initial.m}, deg_to_rad(*amplitude), *omega);
      steady.predicted_flight_after_s[0] = orbit.kinematics.flight_right_s;
      steady.predicted_flight_after_s[1] = orbit.kinematics.flight_left_s;
      steady.predicted_flight_s = 0.5 * (orbit.kinematics.flight_right_s + orbit.kinematics.flight_left_s);
      for (const Edge edge : {Edge::kRight, Edge::kLeft})
        steady.predicted_position_m[index_of(edge)] = contact_from_pivot(s.plant, edge, orbit.kinematics.R);
      steady.predicted_phase_rad[0] = wrapped(orbit.phase_right_rad);
      steady.predicted_phase_rad[1] = wrapped(orbit.phase_left_rad);
    } else if (s.plant.kind == PlantKind::kBall) {
      const std::optional<double> amplitude = parameter(s, "amplitude_m");
      if (!amplitude) return;
      const analytic::BallOrbit orbit =
          analytic::period_n_orbit(scenario::ball_model(s.plant), *amplitude, *omega, s.initial.n);
      steady.predicted_flight_s = steady.predicted_flight_after_s[0] = orbit.flight_time_s;
      steady.predicted_position_m[0] = orbit.fixed_point.s_m;
      steady.predicted_phase_rad[0] = wrapped(orbit.phase_rad);
    }
  } catch (const std::exception&) {
    // No such orbit for these parameters: nothing to predict.
  }
}

// The sinusoid's phase offset phi0: its argument is omega t + phi0, and an
// orbit's impact phase (6.53)/(6.58) is a value of that argument, not of
// omega t. With impact_at_t0 the controller puts the orbit's right impact
// phase at the start.
double phase_offset(const scenario::Scenario& s, const SteadyState& steady, double omega, double t_start_s) {
  const auto found = s.controller.parameters.find("phase_rad");
  if (found == s.controller.parameters.end()) return 0.0;
  if (found->second == "impact_at_t0")
    return std::isnan(steady.predicted_phase_rad[0]) ? 0.0 : steady.predicted_phase_rad[0] - omega * t_start_s;
  return parameter(s, "phase_rad").value_or(0.0);
}

}  // namespace

SteadyState steady_state(const scenario::Scenario& s, const std::vector<TrueImpact>& impacts, double t_start_s) {
  SteadyState steady;
  predict(s, steady);
  if (impacts.size() < 8) return steady;
  const std::size_t first = steady_window_start(impacts.size());
  const std::optional<double> omega = parameter(s, "omega_radps");
  const double phi0 = omega ? phase_offset(s, steady, *omega, t_start_s) : 0.0;
  Moments flights, flights_after[2], positions[2], phases[2];
  for (std::size_t i = first; i < impacts.size(); ++i) {
    const TrueImpact& impact = impacts[i];
    const int edge = impact.arm == 1 ? 1 : 0;
    positions[edge].add(impact.contact_position);
    // The phase's spread is measured about the prediction (or the first
    // phase) so that a cluster across 0 = 2 pi is not split.
    if (omega) {
      const double phase = *omega * impact.t_s + phi0;
      const double centre = std::isnan(steady.predicted_phase_rad[edge]) ? wrapped(*omega * impacts[first].t_s + phi0)
                                                                          : steady.predicted_phase_rad[edge];
      phases[edge].add(centre + std::remainder(phase - centre, 2.0 * kPi));
    }
    const double flight = impact.t_s - impacts[i - 1].t_s;
    flights.add(flight);
    flights_after[impacts[i - 1].arm == 1 ? 1 : 0].add(flight);
  }
  steady.impacts = static_cast<int>(impacts.size() - first);
  steady.flight_mean_s = flights.mean();
  steady.flight_std_s = flights.std();
  for (int edge = 0; edge < 2; ++edge) {
    steady.flight_after_mean_s[edge] = flights_after[edge].mean();
    steady.flight_after_std_s[edge] = flights_after[edge].std();
    steady.position_mean_m[edge] = positions[edge].mean();
    steady.position_std_m[edge] = positions[edge].std();
    if (phases[edge].n > 0) {
      steady.phase_mean_rad[edge] = wrapped(phases[edge].mean());
      steady.phase_std_rad[edge] = phases[edge].std();
    }
  }
  return steady;
}

std::string verdict(const closed_loop::ClosedLoopResult& result, const SteadyState& steady) {
  if (result.outcome == closed_loop::RunOutcome::kLost) return "lost";
  if (closed_loop::is_fault(result.outcome)) return "fault";
  bool settled = steady.impacts > 0;
  for (int edge = 0; edge < 2; ++edge) {
    const double mean = steady.flight_after_mean_s[edge], spread = steady.flight_after_std_s[edge];
    if (!std::isnan(mean) && !(spread < 1e-3 * mean)) settled = false;
  }
  return settled ? "stabilised" : "completed";
}

}  // namespace wiper::runner

// The exact planar model of Wiper (5.1)-(5.2)
// driven by the sinusoidal arms of a map orbit, started from that orbit's
// (perturbed) fixed point. The exact model has its own periodic orbit, near the
// map's; the run reports how fast it settles there and how far it lies from the
// map's prediction.

#include <cmath>

#include "analytic/perturbed_iteration.h"
#include "analytic/planar_dynamics.h"
#include "analytic/planar_projection.h"
#include "analytic/return_map.h"
#include "core/units.h"

namespace wiper::analytic {

namespace {

// The impact state in the scaled coordinates of (6.63), with the phase taken
// relative to the map orbit's impact phase on that edge.
Eigen::Vector4d scaled(const WedgeMapState& state, const SinusoidalOrbit& orbit, double g) {
  const double w = orbit.kinematics.omega_radps;
  const double phase = state.edge == Edge::kRight ? orbit.phase_right_rad : orbit.phase_left_rad;
  return {state.Vr * w / g, state.Vn * w / g, state.R * w * w / (kPi * g),
          std::remainder(w * state.t_s - phase, 2.0 * kPi)};
}

double mean_of_last_quarter(const std::vector<double>& values) {
  if (values.size() < 4) return NAN;
  double sum = 0;
  const size_t first = values.size() - values.size() / 4;
  for (size_t i = first; i < values.size(); ++i) sum += values[i];
  return sum / static_cast<double>(values.size() - first);
}

}  // namespace

IterationOutcome iterate_planar(const IterationRequest& request) {
  const ModelParameters& options = request.model;
  const PlanarModel model = options.planar_model();
  const WedgeModel wedge = wedge_model_of(model);
  const SinusoidalOrbit orbit = sinusoidal_orbit(wedge, Actuation::kRotational, options.label(),
                                                 options.amplitude(), options.omega_radps, options.rho);
  const int steps = options.label().is_period_one() && orbit.kinematics.rho == 1.0 ? 1 : 2;
  const OrbitReturnMap map(wedge, orbit, steps);
  const Eigen::Vector4d fixed = map.fixed_point();
  const double scale = fixed.head<3>().cwiseAbs().maxCoeff(), g = wedge.g_mps2;
  const Eigen::Vector4d perturbed = fixed + Eigen::Vector4d::Constant(request.perturbation * scale);
  PlanarState state = to_planar_state(model.geometry, map.motions(), map.to_state(perturbed));

  IterationOutcome outcome;
  outcome.steps_per_return = steps;
  outcome.error_column = 9;
  outcome.spectral_radius = analyse_spectrum(map.jacobian()).spectral_radius;
  IterationTable& table = outcome.impacts;
  table.columns = {"impact", "t_s", "edge", "r_m", "flight_s", "Vr_mps", "Vn_mps", "R_m",
                   "change", "map_mismatch"};
  std::vector<Eigen::Vector4d> history;
  std::vector<double> changes, mismatches, flights, distances;
  const int impacts = request.returns * steps;
  double previous_t = state.t_s;
  for (int k = 1; k <= impacts; ++k) {
    const PlanarEvent event = next_impact(model, map.motions(), state);
    if (event.status != PlanarStatus::kImpact) {
      outcome.lost_reason = "the puck left the exact planar model at impact " + std::to_string(k) +
                            ": " + to_string(event.status) + ": " + event.reason;
      break;
    }
    const WedgeMapState projected = to_map_state(model.geometry, event.state, event.edge);
    const Eigen::Vector4d x = scaled(projected, orbit, g);
    const WedgeMapState predicted =
        event.edge == Edge::kRight ? orbit_state_right(orbit) : orbit_state_left(orbit);
    Eigen::Vector4d map_x = scaled(predicted, orbit, g);
    const double mismatch = (x - map_x).norm() / scale;
    // Convergence to the exact model's own orbit: the change since the same
    // impact of the previous pattern.
    const double change = history.size() >= static_cast<size_t>(steps)
                              ? (x - history[history.size() - steps]).norm() / scale
                              : NAN;
    history.push_back(x);
    const EdgePose pose = edge_pose(model.geometry, map.motions(), event.edge, event.state.t_s);
    const double r = (event.state.position - model.geometry.puck_radius_m * pose.normal - pose.pivot)
                         .dot(pose.direction);
    const double flight = event.state.t_s - previous_t;
    previous_t = event.state.t_s;
    table.add_row().add(k).add(event.state.t_s).add(to_string(event.edge)).add(r).add(flight)
        .add(projected.Vr).add(projected.Vn).add(projected.R).add(change).add(mismatch);
    if (!std::isnan(change)) changes.push_back(change);
    mismatches.push_back(mismatch);
    flights.push_back(flight);
    distances.push_back(r);
    state = event.state;
  }
  outcome.returns_done = static_cast<int>(history.size()) / steps;
  outcome.initial_error = changes.empty() ? NAN : changes.front();
  outcome.final_error = changes.empty() ? NAN : changes.back();
  // Changes are per impact; a return is `steps` impacts.
  outcome.observed_rate = std::pow(contraction_rate(changes), steps);
  outcome.extra = {
      {"map's flight time right -> left", orbit.kinematics.flight_right_s, "s"},
      {"steady flight time (mean of the last quarter)", mean_of_last_quarter(flights), "s"},
      {"map's impact distance from the vertex", orbit.kinematics.R * std::cos(model.geometry.theta_rad), "m"},
      {"steady impact distance from the pivot (last quarter)", mean_of_last_quarter(distances), "m"},
      {"steady mismatch to the map's orbit (last quarter)", mean_of_last_quarter(mismatches), "relative"}};
  return outcome;
}

}  // namespace wiper::analytic

#include "analytic/planar_dynamics.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "core/parameter_error.h"

namespace wiper::analytic {

const char* to_string(PlanarStatus status) {
  switch (status) {
    case PlanarStatus::kImpact: return "impact";
    case PlanarStatus::kGrazing: return "grazing";
    case PlanarStatus::kSticking: return "sticking";
    case PlanarStatus::kLost: return "lost";
  }
  return "?";
}

namespace {

// Reasons quote lengths to the millimetre's neighbourhood: enough to see why.
std::string metres(double value) {
  std::ostringstream out;
  out.precision(4);
  out << value << " m";
  return out.str();
}

// How long the search may run. The arms' points all lie at y >= -L (pivots on
// y = 0, unit directions), so a centre below -(L + r) can touch none of them.
struct FlightWindow {
  double horizon_s = 0;
  bool capped = false;  // true when max_horizon_s, not the fall, set the horizon
};

FlightWindow flight_window(const PlanarModel& model, const PlanarState& state,
                           const PlanarSearch& search) {
  const double g = model.g_mps2;
  const double floor_y = -(model.geometry.edge_length_m + model.geometry.puck_radius_m);
  const double vy = state.velocity.y();
  const double discriminant = vy * vy + 2.0 * g * (state.position.y() - floor_y);
  FlightWindow window;
  if (discriminant < 0.0) return window;  // below the floor, never back up to it
  const double fall_s = (vy + std::sqrt(discriminant)) / g;  // (5.1) solved for y = floor
  window.horizon_s = std::max(0.0, std::min(fall_s, search.max_horizon_s));
  window.capped = fall_s > search.max_horizon_s;
  return window;
}

double sampling_step(const EdgeMotions& motions, const FlightWindow& window,
                     const PlanarSearch& search) {
  const double motion_step =
      std::min(motions.right->sampling_step_s(), motions.left->sampling_step_s());
  return std::min(motion_step, window.horizon_s / search.samples_per_flight);
}

PlanarEvent lost(const PlanarState& state, Edge edge, std::string reason) {
  PlanarEvent event;
  event.status = PlanarStatus::kLost;
  event.edge = edge;
  event.state = state;
  event.velocity_before = state.velocity;
  event.reason = std::move(reason);
  return event;
}

// A start behind an arm's line is outside the wedge: no flight from there is
// described by this model.
std::optional<PlanarEvent> outside_start(const PlanarModel& model, const EdgeMotions& motions,
                                         const PlanarState& state, const PlanarSearch& search) {
  for (const Edge edge : {Edge::kRight, Edge::kLeft}) {
    const double gap = edge_gap(model, motions, edge, state, state.t_s).gap;
    if (gap < -search.start_tolerance_m) {
      return lost(state, edge,
                  std::string("starts outside the wedge, ") + metres(-gap) + " behind the " +
                      to_string(edge) + " arm's line");
    }
  }
  return std::nullopt;
}

// Turns the first zero of h on `edge` into an event: impact on the arm's face,
// graze, or a crossing of the arm's line off the arm (lost).
PlanarEvent classify(const PlanarModel& model, const EdgeMotions& motions,
                     const PlanarState& start, Edge edge, const Crossing& crossing) {
  const PlanarGeometry& geometry = model.geometry;
  const PlanarState at = ballistic(model, start, crossing.time);
  const EdgePose pose = edge_pose(geometry, motions, edge, crossing.time);
  const Eigen::Vector2d contact = at.position - geometry.puck_radius_m * pose.normal;
  const double s = (contact - pose.pivot).dot(pose.direction);  // along the arm
  const std::string arm = std::string("the ") + to_string(edge) + " arm";
  if (crossing.status == CrossingStatus::kGrazing) {
    PlanarEvent event = lost(at, edge, "grazes the line of " + arm + " at " + metres(s) +
                                           " from its pivot" +
                                           (s < 0.0 || s > geometry.edge_length_m
                                                ? " (off the arm: no contact there)"
                                                : ""));
    event.status = PlanarStatus::kGrazing;
    return event;
  }
  if (s < 0.0) {
    const std::string where = geometry.pivot_separation_m > 0.0
                                  ? "fell through the gap between the pivots"
                                  : "passed below the vertex";
    return lost(at, edge, where + ": crossed the line of " + arm + " " + metres(-s) +
                              " below its pivot");
  }
  if (s > geometry.edge_length_m) {
    return lost(at, edge, "flew over the end of " + arm + ": crossed its line " +
                              metres(s - geometry.edge_length_m) + " beyond the tip");
  }
  PlanarEvent event;
  event.status = PlanarStatus::kImpact;
  event.edge = edge;
  event.state = at;
  event.velocity_before = at.velocity;
  event.state.velocity = impact_velocity(model, pose, at.position, at.velocity);
  event.state.last_edge = edge;
  event.reason = "impact on " + arm + " at " + metres(s) + " from its pivot";
  return event;
}

}  // namespace

GapSample edge_gap(const PlanarModel& model, const EdgeMotions& motions, Edge edge,
                   const PlanarState& start, double t_s) {
  const PlanarState at = ballistic(model, start, t_s);
  const EdgePose pose = edge_pose(model.geometry, motions, edge, t_s);
  const Eigen::Vector2d contact = at.position - model.geometry.puck_radius_m * pose.normal;
  // d/dt[(p - P) . n] = v . n + (p - P) . n_dot = (v - u(c)) . n, since n turns
  // at the arm's rate and c differs from p only along n.
  return {(at.position - pose.pivot).dot(pose.normal) - model.geometry.puck_radius_m,
          (at.velocity - pose.point_velocity(contact)).dot(pose.normal)};
}

Eigen::Vector2d impact_velocity(const PlanarModel& model, const EdgePose& pose,
                                const Eigen::Vector2d& position,
                                const Eigen::Vector2d& velocity_before) {
  const Eigen::Vector2d contact = position - model.geometry.puck_radius_m * pose.normal;
  const double un = pose.point_velocity(contact).dot(pose.normal);
  const double vn_before = velocity_before.dot(pose.normal);
  const double vn_after = un - model.restitution * (vn_before - un);  // (5.2), normal line
  // (5.2), tangential line: frictionless, so only the normal component changes.
  return velocity_before + (vn_after - vn_before) * pose.normal;
}

PlanarEvent next_impact(const PlanarModel& model, const EdgeMotions& motions,
                        const PlanarState& state, const PlanarSearch& search) {
  model.validate();
  if (motions.right == nullptr || motions.left == nullptr) {
    throw ParameterError("edge motions", "missing", "a Motion for each edge");
  }
  if (auto outside = outside_start(model, motions, state, search)) return *outside;
  const FlightWindow window = flight_window(model, state, search);
  const Edge fallback = state.last_edge.value_or(Edge::kRight);
  if (window.horizon_s <= 0.0) {
    return lost(state, fallback, "is already below the arms and falling away");
  }
  const CrossingSearch crossing_search{sampling_step(motions, window, search), window.horizon_s,
                                       search.time_tolerance_s, search.gap_tolerance_m};
  std::optional<std::pair<Edge, Crossing>> first;
  for (const Edge edge : {Edge::kRight, Edge::kLeft}) {
    const Crossing crossing = first_crossing(
        [&](double t) { return edge_gap(model, motions, edge, state, t); }, state.t_s,
        crossing_search);
    if (crossing.status == CrossingStatus::kSticking) {
      PlanarEvent event = lost(state, edge, std::string("does not leave the ") +
                                                to_string(edge) +
                                                " arm: no relative normal velocity away from it");
      event.status = PlanarStatus::kSticking;
      return event;
    }
    if (crossing.status == CrossingStatus::kNone) continue;
    if (!first || crossing.time < first->second.time) first.emplace(edge, crossing);
  }
  if (!first) {
    const PlanarState end = ballistic(model, state, state.t_s + window.horizon_s);
    return lost(end, fallback,
                window.capped ? "no impact within the search horizon"
                              : "falls away below the arms without meeting them");
  }
  return classify(model, motions, state, first->first, first->second);
}

std::vector<PlanarEvent> run_impacts(const PlanarModel& model, const EdgeMotions& motions,
                                     const PlanarState& start, int count,
                                     const PlanarSearch& search) {
  std::vector<PlanarEvent> events;
  PlanarState state = start;
  for (int k = 0; k < count; ++k) {
    events.push_back(next_impact(model, motions, state, search));
    if (events.back().status != PlanarStatus::kImpact) break;
    state = events.back().state;
  }
  return events;
}

}  // namespace wiper::analytic

#include "analytic/wedge_map.h"

#include <cmath>
#include <utility>

namespace wiper::analytic {

const char* to_string(MapStatus status) {
  switch (status) {
    case MapStatus::kOk: return "ok";
    case MapStatus::kStuck: return "stuck";
    case MapStatus::kSameEdge: return "same-edge";
    case MapStatus::kBelowVertex: return "below-vertex";
  }
  return "?";
}

WedgeFlight wedge_flight(const WedgeModel& model, double Vr, double Vn, double R) {
  WedgeFlight flight;
  if (!(Vn > 0.0)) {
    flight.status = MapStatus::kStuck;
    return flight;
  }
  const double g = model.g_mps2;
  const double a2 = model.alpha() * model.alpha();
  const double b = (2.0 * Vr + (a2 - 1.0) * Vn) / (1.0 + a2);
  const double discriminant = b * b + 4.0 * g * R / (1.0 + a2);
  if (discriminant < 0.0) {
    flight.status = MapStatus::kBelowVertex;
    return flight;
  }
  flight.Vn_before = std::sqrt(discriminant);          // (6.2)
  flight.Vr_before = Vn - Vr - flight.Vn_before;       // (6.2)
  flight.time_s = (flight.Vn_before + b) / g;          // (6.5)
  // Energy conservation through the flight, the position update of (6.3).
  flight.R_next = R - (flight.Vr_before * flight.Vr_before - Vr * Vr) / (2.0 * g) -
                  a2 * (flight.Vn_before * flight.Vn_before - Vn * Vn) / (2.0 * g);
  // The puck is back on the edge it left after 2 Vn / g: it must reach the
  // other edge first for the alternating map to apply.
  if (flight.time_s >= 2.0 * Vn / g) flight.status = MapStatus::kSameEdge;
  else if (flight.R_next < 0.0) flight.status = MapStatus::kBelowVertex;
  return flight;
}

namespace {

// The part both maps share: the flight to the other edge, then `impact_rule`
// (flight, the edge's motion at the impact) -> post-impact (Vr, Vn).
template <typename ImpactRule>
MapStep step_map(const WedgeModel& model, const EdgeMotions& motions, const WedgeMapState& state,
                 ImpactRule impact_rule) {
  MapStep step;
  const WedgeFlight flight = wedge_flight(model, state.Vr, state.Vn, state.R);
  step.status = flight.status;
  if (flight.status != MapStatus::kOk) return step;
  const Edge edge = other(state.edge);
  const double t = state.t_s + flight.time_s;
  const auto [Vr, Vn] = impact_rule(flight, motions.of(edge).at(t));
  step.next = {t, edge, Vr, Vn, flight.R_next};
  if (!(Vn > 0.0)) step.status = MapStatus::kStuck;
  return step;
}

}  // namespace

MapStep step_linear_map(const WedgeModel& model, const EdgeMotions& motions,
                        const WedgeMapState& state) {
  const double e = model.restitution, sin_theta = std::sin(model.theta_rad);
  return step_map(model, motions, state, [&](const WedgeFlight& flight, const MotionSample& s) {
    const double S_dot = s.velocity / sin_theta;
    return std::pair{flight.Vr_before, e * flight.Vn_before + (1.0 + e) * S_dot};  // (6.1)
  });
}

MapStep step_rotational_map(const WedgeModel& model, const EdgeMotions& motions,
                            const WedgeMapState& state) {
  const double e = model.restitution, alpha = model.alpha();
  return step_map(model, motions, state, [&](const WedgeFlight& flight, const MotionSample& mu) {
    const double c = std::cos(mu.position), s = std::sin(mu.position);
    const double sin_2mu = std::sin(2.0 * mu.position);
    // (6.61): J(mu) = M(-mu) diag(1, -e) M(mu), applied to the pre-impact
    // velocity, whose normal component points toward the edge (hence the minus).
    const double Vr_minus = flight.Vr_before, Vn_minus = -flight.Vn_before;
    const double J11 = c * c - e * s * s, J12 = 0.5 * alpha * (1.0 + e) * sin_2mu;
    const double J21 = 0.5 * (1.0 + e) / alpha * sin_2mu, J22 = s * s - e * c * c;
    // (6.59)-(6.60): the edge point at R moves at R mu_dot along its normal,
    // which M(-mu) brings back to the fixed frame.
    const double push = (1.0 + e) / alpha * flight.R_next * mu.velocity;
    return std::pair{J11 * Vr_minus + J12 * Vn_minus - alpha * s * push,
                     J21 * Vr_minus + J22 * Vn_minus + c * push};
  });
}

}  // namespace wiper::analytic

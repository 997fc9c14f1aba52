#include "analysis/compare/steady_state.h"

#include <cmath>

#include "analytic/planar_projection.h"
#include "core/statistics.h"
#include "core/units.h"

namespace wiper::compare {

namespace {

// The contact point's distance from the pivot, along the arm as it is at mu = 0
// (the orbit's impacts have mu = 0; elsewhere the arm's rotation is small).
double contact_distance(const analytic::PlanarGeometry& geometry, Edge edge, const Eigen::Vector2d& centre) {
  const analytic::EdgePose pose = analytic::nominal_pose(geometry, edge);
  return (centre - geometry.puck_radius_m * pose.normal - pose.pivot).dot(pose.direction);
}

}  // namespace

std::optional<SteadyState> steady_state(const std::vector<ImpactRecord>& records,
                                        const analytic::PlanarModel& model,
                                        const std::optional<SinusoidOrbit>& orbit) {
  if (records.size() < 8) return std::nullopt;
  SteadyState out;
  const std::size_t first = steady_window_start(records.size());
  out.first_k = static_cast<int>(first) + 1;
  out.impacts = static_cast<int>(records.size() - first);
  Moments flight, contact[2], phase[2], Vr[2], Vn[2], R[2];
  for (std::size_t i = first; i < records.size(); ++i) {
    const ImpactRecord& r = records[i];
    const Edge edge = static_cast<Edge>(r.truth.arm);
    const int e = r.truth.arm;
    flight.add(r.truth.t_s - records[i - 1].truth.t_s);
    contact[e].add(r.truth.contact_position);
    const analytic::WedgeMapState s =
        analytic::to_map_state(model.geometry, {r.truth.t_s, r.after.position, r.after.velocity, edge}, edge);
    Vr[e].add(s.Vr);
    Vn[e].add(s.Vn);
    R[e].add(s.R);
    if (orbit) {  // deviations from the orbit's phase, so that the mean does not wrap
      const double w = orbit->orbit.kinematics.omega_radps;
      phase[e].add(std::remainder(w * r.truth.t_s + orbit->phase_offset_rad - orbit->impact_phase(edge), 2 * kPi));
    }
  }
  out.flight_mean_s = flight.mean();
  out.flight_std_s = flight.std();
  for (int e = 0; e < 2; ++e) {
    EdgeSteadyState& s = out.edge[e];
    s.impacts = contact[e].n;
    s.contact_mean_m = contact[e].mean();
    s.contact_std_m = contact[e].std();
    s.Vr_mean = Vr[e].mean();
    s.Vn_mean = Vn[e].mean();
    s.R_mean = R[e].mean();
    if (orbit && phase[e].n > 0) {
      const double predicted = std::fmod(orbit->impact_phase(static_cast<Edge>(e)), 2 * kPi);
      out.predicted_phase_rad[e] = predicted;
      s.phase_mean_rad = std::fmod(predicted + phase[e].mean() + 2 * kPi, 2 * kPi);
      s.phase_std_rad = phase[e].std();
    }
  }
  if (orbit) {
    const analytic::WedgeMapState star = analytic::orbit_state_right(orbit->orbit);
    out.predicted_flight_s = orbit->orbit.kinematics.flight_right_s;
    out.predicted_Vr = star.Vr;
    out.predicted_Vn = star.Vn;
    out.predicted_R = star.R;
    const analytic::FixedMotion rest;  // mu = 0 at the orbit's impacts
    const analytic::PlanarState on_arm = analytic::to_planar_state(model.geometry, {&rest, &rest}, star);
    out.predicted_contact_m = contact_distance(model.geometry, Edge::kRight, on_arm.position);
  }
  return out;
}

}  // namespace wiper::compare

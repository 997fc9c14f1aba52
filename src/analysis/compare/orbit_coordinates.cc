#include "analysis/compare/orbit_coordinates.h"

#include <cmath>

#include "analytic/planar_projection.h"
#include "analytic/return_map.h"
#include "core/units.h"

namespace wiper::compare {

OrbitCoordinates::OrbitCoordinates(const analytic::PlanarModel& model, const SinusoidOrbit& orbit)
    : model_(model), orbit_(orbit) {}

Eigen::Vector4d OrbitCoordinates::of(const analytic::PlanarState& post_impact, Edge edge) const {
  const analytic::WedgeMapState s = analytic::to_map_state(model_.geometry, post_impact, edge);
  const double w = orbit_.orbit.kinematics.omega_radps, g = model_.g_mps2;
  const double phase = std::remainder(w * s.t_s + orbit_.phase_offset_rad - orbit_.impact_phase(edge), 2.0 * kPi);
  return {s.Vr * w / g, s.Vn * w / g, s.R * w * w / (kPi * g), phase};
}

analytic::WedgeMapState OrbitCoordinates::state(const Eigen::Vector4d& x, Edge edge, double t_near_s) const {
  const double w = orbit_.orbit.kinematics.omega_radps, g = model_.g_mps2;
  const double period = 2.0 * kPi / w;
  // The instants with phase x_4 are t_e + x_4 / w + j period.
  const double t_orbit = (orbit_.impact_phase(edge) - orbit_.phase_offset_rad + x[3]) / w;
  const double t = t_orbit + std::round((t_near_s - t_orbit) / period) * period;
  return {t, edge, x[0] * g / w, x[1] * g / w, x[2] * kPi * g / (w * w)};
}

Eigen::Vector4d OrbitCoordinates::analytic_fixed_point() const {
  return analytic::OrbitReturnMap(analytic::wedge_model_of(model_), orbit_.orbit, 1).fixed_point();
}

}  // namespace wiper::compare

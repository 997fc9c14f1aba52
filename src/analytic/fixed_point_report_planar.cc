// The fixed-point report of the exact planar model (5.1)-(5.2), beside the
// fixed point of B~ (6.60) whose arm motions drive it.

#include <cmath>

#include "analytic/fixed_point_report.h"
#include "analytic/planar_orbit.h"
#include "analytic/planar_projection.h"
#include "core/units.h"

namespace wiper::analytic {

AnalyticReport planar_fixed_point_report(const ModelParameters& options) {
  const PlanarModel model = options.planar_model();
  const OrbitLabel label = options.label();
  const double amplitude = options.amplitude();
  PlanarNewtonSettings newton;
  newton.jacobian = options.jacobian;
  const PlanarFixedPoint fixed =
      planar_fixed_point(model, label, amplitude, options.omega_radps, options.rho, newton);
  const SinusoidalOrbit orbit = sinusoidal_orbit(wedge_model_of(model), Actuation::kRotational,
                                                 label, amplitude, options.omega_radps, options.rho);
  const PlanarReturnMap map(model, orbit);
  const double w = options.omega_radps, g = model.g_mps2;

  AnalyticReport report;
  report.command = "analytic fixed-point";
  report.parameters = {{"model", "planar"},
                       {"theta_deg", options.theta_deg},
                       {"e", model.restitution},
                       {"g_mps2", g},
                       {"n", label.n},
                       {"m", label.m},
                       {"omega_radps", w},
                       {"amplitude_deg", rad_to_deg(amplitude)},
                       {"pivot_separation_m", model.geometry.pivot_separation_m},
                       {"puck_radius_m", model.geometry.puck_radius_m},
                       {"arm_length_m", model.geometry.edge_length_m},
                       {"jacobian", to_string(newton.jacobian)}};
  report.add_quantity("impacts per return", fixed.steps, "", "");
  report.add_quantity("Newton steps", fixed.iterations, "", "");
  report.add_quantity("Newton residual |P(x) - x| / |x|", fixed.residual, "", "");
  report.add_quantity("amplitudes continued through",
                      static_cast<double>(fixed.continuation.size()), "", "");
  // The section's coordinates (6.63) back in physical units, exact beside B~.
  const Eigen::Vector4d& x = fixed.x;
  const Eigen::Vector4d& y = fixed.map_x;
  report.add_quantity("Vr after right impact, exact", x[0] * g / w, "m/s (scaled)", "(5.2)");
  report.add_quantity("Vr after right impact, B~", y[0] * g / w, "m/s (scaled)", "(6.50)");
  report.add_quantity("|Vn| after right impact, exact", x[1] * g / w, "m/s (scaled)", "(5.2)");
  report.add_quantity("|Vn| after right impact, B~", y[1] * g / w, "m/s (scaled)", "(6.48)");
  report.add_quantity("R at right impact, exact", x[2] * kPi * g / (w * w), "m (scaled)", "(5.1)");
  report.add_quantity("R at right impact, B~", y[2] * kPi * g / (w * w), "m (scaled)", "(6.51)");
  report.add_quantity("right impact phase, exact minus B~", rad_to_deg(x[3] - y[3]), "deg", "");
  const PlanarState state =
      to_planar_state(model.geometry, map.map().motions(), map.map().to_state(x));
  const EdgePose pose = edge_pose(model.geometry, map.map().motions(), Edge::kRight, state.t_s);
  const double along =
      (state.position - model.geometry.puck_radius_m * pose.normal - pose.pivot).dot(pose.direction);
  report.add_quantity("right impact distance from the pivot, exact", along, "m", "");
  // A throw onto the exact orbit (initial.throw of a scenario whose sinusoid
  // has phase_rad 0): the puck halfway through the right-to-left flight.
  if (const auto impacts = planar_orbit_impacts(map, orbit, x)) {
    const PlanarState halfway = ballistic(model, state, 0.5 * (impacts->time_s[0] + impacts->time_s[1]));
    const char* prefix = "halfway through the right-to-left flight, exact: ";
    report.add_quantity(std::string(prefix) + "t", halfway.t_s, "s", "");
    report.add_quantity(std::string(prefix) + "x", halfway.position.x(), "m", "");
    report.add_quantity(std::string(prefix) + "y", halfway.position.y(), "m", "");
    report.add_quantity(std::string(prefix) + "vx", halfway.velocity.x(), "m/s", "");
    report.add_quantity(std::string(prefix) + "vy", halfway.velocity.y(), "m/s", "");
  }
  report.add_quantity("B~'s spectral radius",
                      orbit_spectrum(wedge_model_of(model), orbit).spectral_radius, "", "(6.63)");
  report.fixed_point = fixed.x;
  report.jacobian = fixed.jacobian;
  report.spectrum = fixed.spectrum;
  return report;
}

}  // namespace wiper::analytic

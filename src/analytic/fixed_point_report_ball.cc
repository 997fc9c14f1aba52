// The fixed-point report of the 1D bouncing ball: the exact model (3.4)-(3.6)
// and the small-amplitude map.

#include "analytic/ball_model.h"
#include "analytic/ball_orbits.h"
#include "analytic/jacobian.h"
#include "analytic/fixed_point_report.h"
#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::analytic {

AnalyticReport ball_fixed_point_report(const ModelParameters& options) {
  const BallModel model = options.ball_model();
  require_in_range("n", options.n, 1, 1000, Bound::kClosed, Bound::kClosed);
  const double amplitude = options.amplitude();
  const BallOrbit orbit = period_n_orbit(model, amplitude, options.omega_radps, options.n);
  AnalyticReport report;
  report.command = "analytic fixed-point";
  report.parameters = {{"model", to_string(options.kind)}, {"e", model.restitution},
                       {"g_mps2", model.g_mps2}, {"n", options.n},
                       {"omega_radps", options.omega_radps}, {"amplitude_m", amplitude}};
  report.add_quantity("Gamma = A omega^2 / g", orbit.gamma, "", "(3.7)");
  report.add_quantity("existence: Gamma >=", existence_gamma(model, options.n), "", "(3.17)");
  report.add_quantity("stable below Gamma (exact model)",
                      exact_stability_limit_gamma(model, options.n), "", "(3.17)");
  report.add_quantity("stable below Gamma (small-amplitude map)",
                      map_stability_limit_gamma(model, options.n), "", "(6.43) form");
  report.add_quantity("impact phase phi*", rad_to_deg(orbit.phase_rad), "deg", "Holmes");
  report.add_quantity("post-impact velocity v*", orbit.velocity_mps, "m/s", "Holmes");
  report.add_quantity("impact position s*", orbit.fixed_point.s_m, "m", "(3.7)");
  report.add_quantity("flight time", orbit.flight_time_s, "s", "(3.8)");
  report.add_quantity("paddle acceleration at impact", orbit.impact_acceleration_mps2, "m/s^2",
                      "(3.19)");
  report.add_quantity("gamma_stat", gamma_stat_mps2(model), "m/s^2", "(4.20)");
  report.fixed_point = Eigen::Vector3d(orbit.fixed_point.t_s, orbit.fixed_point.s_m,
                                       orbit.fixed_point.v_mps);
  report.jacobian = finite_difference_jacobian(model, amplitude, options.omega_radps, options.n,
                                               options.ball_dynamics());
  report.spectrum = analyse_spectrum(report.jacobian);
  return report;
}

}  // namespace wiper::analytic

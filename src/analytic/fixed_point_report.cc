// The fixed-point report of the wedge maps B (6.3) and B~ (6.60), and the
// dispatch to each model's report.

#include "analytic/fixed_point_report.h"

#include <cmath>

#include "analytic/return_map.h"
#include "analytic/wedge_orbits.h"
#include "core/units.h"

namespace wiper::analytic {

AnalyticReport fixed_point_report(const ModelParameters& parameters) {
  if (is_ball(parameters.kind)) return ball_fixed_point_report(parameters);
  if (parameters.kind == ModelKind::kPlanar) return planar_fixed_point_report(parameters);
  return wedge_fixed_point_report(parameters);
}

AnalyticReport wedge_fixed_point_report(const ModelParameters& options) {
  const WedgeModel model = options.wedge_model();
  const OrbitLabel label = options.label();
  const Actuation actuation =
      options.kind == ModelKind::kRotational ? Actuation::kRotational : Actuation::kLinear;
  const bool rotational = actuation == Actuation::kRotational;
  const double amplitude = options.amplitude();
  const SinusoidalOrbit orbit =
      sinusoidal_orbit(model, actuation, label, amplitude, options.omega_radps, options.rho);
  const OrbitKinematics& kin = orbit.kinematics;
  const double minimum =
      minimum_amplitude(model, actuation, label, options.omega_radps, kin.rho);
  const double to_m = std::cos(model.theta_rad);

  AnalyticReport report;
  report.command = "analytic fixed-point";
  report.parameters = {
      {"model", to_string(options.kind)},
      {"theta_deg", options.theta_deg},
      {"e", model.restitution},
      {"g_mps2", model.g_mps2},
      {"n", label.n},
      {"m", label.m},
      {"omega_radps", options.omega_radps},
      {rotational ? "amplitude_deg" : "amplitude_m", rotational ? rad_to_deg(amplitude) : amplitude}};
  report.add_quantity("rho", kin.rho, "", rotational && !label.is_period_one() ? "(6.52)" : "(6.44)");
  report.add_quantity("minimum amplitude", rotational ? rad_to_deg(minimum) : minimum,
                      rotational ? "deg" : "m", "(6.58)");
  if (!label.is_period_one() && !options.rho) {
    // The phase relation's own limit (the orbit exists above it), found on the
    // edge of the arccos domain.
    const auto limit =
        phase_relation_existence_limit(model, actuation, label, options.omega_radps);
    if (limit)
      report.add_quantity("existence limit of (6.52)",
                          rotational ? rad_to_deg(limit->amplitude) : limit->amplitude,
                          rotational ? "deg" : "m", "(6.52)");
  }
  report.add_quantity("|Vn| after right impact", kin.Vn_right, "m/s (scaled)", "(6.48)");
  report.add_quantity("|Vn| after left impact", kin.Vn_left, "m/s (scaled)", "(6.49)");
  report.add_quantity("Vr after right impact", kin.Vr_right, "m/s (scaled)", "(6.50)");
  report.add_quantity("Vr after left impact", kin.Vr_left, "m/s (scaled)", "(6.50)");
  report.add_quantity("R", kin.R, "m (scaled)", "(6.51)");
  report.add_quantity("impact distance r = R cos(theta)", kin.R * to_m, "m", "(6.51)");
  report.add_quantity("flight right -> left", kin.flight_right_s, "s", "(6.44)");
  report.add_quantity("flight left -> right", kin.flight_left_s, "s", "(6.37)");
  report.add_quantity("energy after right impact", kin.energy_right, "J/kg", "(6.46)");
  report.add_quantity("energy after left impact", kin.energy_left, "J/kg", "(6.47)");
  report.add_quantity("impact phase, right (omega t)", rad_to_deg(orbit.phase_right_rad), "deg",
                      rotational ? "(6.53)/(6.58)" : "(6.24)");
  report.add_quantity("impact phase, left (omega t)", rad_to_deg(orbit.phase_left_rad), "deg",
                      rotational ? "(6.53)" : "(6.24)");
  const double w2 = options.omega_radps * options.omega_radps;
  report.add_quantity("edge acceleration at right impact",
                      -amplitude * w2 * std::sin(orbit.phase_right_rad),
                      rotational ? "rad/s^2" : "m/s^2", "(6.62)");
  // orbit_spectrum's linearisation, kept to be reported beside its eigenvalues.
  const OrbitReturnMap map(model, orbit, orbit_return_steps(orbit));
  report.fixed_point = map.fixed_point();
  report.jacobian = map.jacobian();
  report.spectrum = analyse_spectrum(report.jacobian);
  return report;
}

}  // namespace wiper::analytic

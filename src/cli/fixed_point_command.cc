// `wiper analytic fixed-point`: the fixed point of an orbit, its eigenvalues and
// the stability verdict.

#include <cmath>
#include <iostream>
#include <memory>

#include "analytic/return_map.h"
#include "analytic/wedge_orbits.h"
#include "cli/analysis_report.h"
#include "cli/analytic_commands.h"
#include "cli/ball_report.h"
#include "cli/exit_codes.h"
#include "cli/planar_fixed_point_report.h"
#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::cli {

namespace {

Json wedge_fixed_point(const ModelOptions& options) {
  using namespace analytic;
  if (options.kind == ModelKind::kPlanar) return planar_fixed_point_report(options);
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

  Json report{{"command", "analytic fixed-point"}};
  report["parameters"] = {
      {"model", to_string(options.kind)},
      {"theta_deg", options.theta_deg},
      {"e", model.restitution},
      {"g_mps2", model.g_mps2},
      {"n", label.n},
      {"m", label.m},
      {"omega_radps", options.omega_radps},
      {rotational ? "amplitude_deg" : "amplitude_m", rotational ? rad_to_deg(amplitude) : amplitude}};
  add_quantity(report, "rho", kin.rho, "", rotational && !label.is_period_one() ? "(6.52)" : "(6.44)");
  add_quantity(report, "minimum amplitude", rotational ? rad_to_deg(minimum) : minimum,
               rotational ? "deg" : "m", "(6.58)");
  if (!label.is_period_one() && !options.rho) {
    // The phase relation's own limit (the orbit exists above it), found on the
    // edge of the arccos domain.
    const auto limit =
        phase_relation_existence_limit(model, actuation, label, options.omega_radps);
    if (limit)
      add_quantity(report, "existence limit of (6.52)",
                   rotational ? rad_to_deg(limit->amplitude) : limit->amplitude,
                   rotational ? "deg" : "m", "(6.52)");
  }
  add_quantity(report, "|Vn| after right impact", kin.Vn_right, "m/s (scaled)", "(6.48)");
  add_quantity(report, "|Vn| after left impact", kin.Vn_left, "m/s (scaled)", "(6.49)");
  add_quantity(report, "Vr after right impact", kin.Vr_right, "m/s (scaled)", "(6.50)");
  add_quantity(report, "Vr after left impact", kin.Vr_left, "m/s (scaled)", "(6.50)");
  add_quantity(report, "R", kin.R, "m (scaled)", "(6.51)");
  add_quantity(report, "impact distance r = R cos(theta)", kin.R * to_m, "m", "(6.51)");
  add_quantity(report, "flight right -> left", kin.flight_right_s, "s", "(6.44)");
  add_quantity(report, "flight left -> right", kin.flight_left_s, "s", "(6.37)");
  add_quantity(report, "energy after right impact", kin.energy_right, "J/kg", "(6.46)");
  add_quantity(report, "energy after left impact", kin.energy_left, "J/kg", "(6.47)");
  add_quantity(report, "impact phase, right (omega t)", rad_to_deg(orbit.phase_right_rad), "deg",
               rotational ? "(6.53)/(6.58)" : "(6.24)");
  add_quantity(report, "impact phase, left (omega t)", rad_to_deg(orbit.phase_left_rad), "deg",
               rotational ? "(6.53)" : "(6.24)");
  const double w2 = options.omega_radps * options.omega_radps;
  add_quantity(report, "edge acceleration at right impact", -amplitude * w2 * std::sin(orbit.phase_right_rad),
               rotational ? "rad/s^2" : "m/s^2", "(6.62)");
  add_spectrum(report, orbit_spectrum(model, orbit));
  return report;
}

}  // namespace

void register_fixed_point(CLI::App& analytic, std::function<int()>& action) {
  auto options = std::make_shared<ModelOptions>();
  auto json = std::make_shared<bool>(false);
  CLI::App* command = analytic.add_subcommand(
      "fixed-point", "An orbit's fixed point, its eigenvalues and the stability verdict");
  add_model_options(*command, *options);
  command->add_flag("--json", *json, "print machine-readable JSON instead of tables");
  command->callback([&action, options, json] {
    action = [options, json] {
      const Json report =
          is_ball(options->kind) ? ball_fixed_point(*options) : wedge_fixed_point(*options);
      std::cout << (*json ? report.dump(2) + "\n" : render_text(report));
      return kExitOk;
    };
  });
}

}  // namespace wiper::cli

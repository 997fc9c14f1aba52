#include "cli/ball_report.h"

#include <cmath>
#include <stdexcept>

#include "analytic/ball_exact.h"
#include "analytic/ball_map.h"
#include "analytic/ball_orbits.h"
#include "analytic/motion.h"
#include "core/parameter_error.h"
#include "core/units.h"
#include "report/atomic_file.h"
#include "report/csv_table.h"
#include "report/gnuplot_figure.h"

namespace wiper::cli {

namespace {

using analytic::BallDynamics;
using analytic::BallModel;

BallModel ball_model(const ModelOptions& options) {
  BallModel model;
  model.g_mps2 = options.gravity();
  model.restitution = options.restitution;
  model.validate();
  return model;
}

BallDynamics dynamics_of(const ModelOptions& options) {
  return options.kind == ModelKind::kBall ? BallDynamics::kExact : BallDynamics::kSmallAmplitudeMap;
}

// The numeric period-doubling edge, or NaN where the finite differences cannot
// be taken (at e = 0 a perturbed ball sticks to the paddle instead of flying).
double numeric_edge(const BallModel& model, int n, BallDynamics dynamics, double omega) {
  try {
    return analytic::numeric_period_doubling_gamma(model, n, dynamics, omega);
  } catch (const std::domain_error&) {
    return NAN;
  }
}

}  // namespace

Json ball_fixed_point(const ModelOptions& options) {
  const BallModel model = ball_model(options);
  require_in_range("n", options.n, 1, 1000, Bound::kClosed, Bound::kClosed);
  const double amplitude = options.amplitude();
  const analytic::BallOrbit orbit = analytic::period_n_orbit(model, amplitude, options.omega_radps, options.n);
  Json report{{"command", "analytic fixed-point"}};
  report["parameters"] = {{"model", to_string(options.kind)}, {"e", model.restitution},
                          {"g_mps2", model.g_mps2}, {"n", options.n},
                          {"omega_radps", options.omega_radps}, {"amplitude_m", amplitude}};
  add_quantity(report, "Gamma = A omega^2 / g", orbit.gamma, "", "(3.7)");
  add_quantity(report, "existence: Gamma >=", analytic::existence_gamma(model, options.n), "", "(3.17)");
  add_quantity(report, "stable below Gamma (exact model)",
               analytic::exact_stability_limit_gamma(model, options.n), "", "(3.17)");
  add_quantity(report, "stable below Gamma (small-amplitude map)",
               analytic::map_stability_limit_gamma(model, options.n), "", "(6.43) form");
  add_quantity(report, "impact phase phi*", rad_to_deg(orbit.phase_rad), "deg", "Holmes");
  add_quantity(report, "post-impact velocity v*", orbit.velocity_mps, "m/s", "Holmes");
  add_quantity(report, "impact position s*", orbit.fixed_point.s_m, "m", "(3.7)");
  add_quantity(report, "flight time", orbit.flight_time_s, "s", "(3.8)");
  add_quantity(report, "paddle acceleration at impact", orbit.impact_acceleration_mps2, "m/s^2", "(3.19)");
  add_quantity(report, "gamma_stat", analytic::gamma_stat_mps2(model), "m/s^2", "(4.20)");
  const Eigen::Matrix2d jacobian = analytic::finite_difference_jacobian(
      model, amplitude, options.omega_radps, options.n, dynamics_of(options));
  add_spectrum(report, analytic::analyse_spectrum(jacobian));
  return report;
}

IterateOutcome iterate_ball(const IterateRequest& request) {
  const ModelOptions& options = request.model;
  const BallModel model = ball_model(options);
  const double amplitude = options.amplitude(), omega = options.omega_radps, g = model.g_mps2;
  const analytic::BallOrbit orbit = analytic::period_n_orbit(model, amplitude, omega, options.n);
  const analytic::SinusoidalMotion paddle(amplitude, omega);
  // Perturb both scaled coordinates of (4.1), ((omega/g) v, omega t), by the
  // same relative amount of the orbit's scale n pi.
  const double scale = options.n * kPi;
  analytic::BallState state = orbit.fixed_point;
  state.v_mps += request.perturbation * scale * g / omega;
  state.t_s += request.perturbation * scale / omega;
  state.s_m = paddle.at(state.t_s).position;

  IterateOutcome outcome;
  outcome.spectral_radius = analytic::analyse_spectrum(analytic::finite_difference_jacobian(
                                model, amplitude, omega, options.n, dynamics_of(options)))
                                .spectral_radius;
  report::CsvTable table({"impact", "t_s", "s_m", "v_mps", "error"});
  std::vector<double> errors;
  for (int k = 0; k <= request.returns; ++k) {
    const double t_orbit = orbit.fixed_point.t_s + k * orbit.flight_time_s;
    const double error = std::hypot(omega / g * (state.v_mps - orbit.velocity_mps),
                                    omega * (state.t_s - t_orbit)) / scale;
    errors.push_back(error);
    table.add_row().add(k).add(state.t_s).add(state.s_m).add(state.v_mps).add(error);
    if (k == request.returns) break;
    const analytic::BallStep step = options.kind == ModelKind::kBall
                                        ? analytic::step_ball_exact(model, paddle, state)
                                        : analytic::step_ball_map(model, paddle, state);
    if (step.event != analytic::BallEvent::kImpact) {
      outcome.lost_reason = "the ball stopped bouncing after impact " + std::to_string(k) + ": " +
                            analytic::to_string(step.event);
      break;
    }
    state = step.next;
  }
  outcome.impacts_csv = table.to_string();
  outcome.error_column = 5;
  outcome.returns_done = static_cast<int>(errors.size()) - 1;
  outcome.initial_error = errors.front();
  outcome.final_error = errors.back();
  outcome.observed_rate = contraction_rate(errors);
  return outcome;
}

Json ball_region(const RegionRequest& request, const std::filesystem::path& dir) {
  require_in_range("n", request.ball_n, 1, 1000, Bound::kClosed, Bound::kClosed);
  std::vector<double> es = request.e_values;
  if (es.empty())
    for (int i = 0; i <= 98; ++i) es.push_back(i / 100.0);
  constexpr double kOmega = 2.0 * kPi;  // time scale only: Gamma is what matters
  report::CsvTable table({"e", "existence_gamma", "exact_limit_closed_form", "exact_limit_numeric",
                          "map_limit_closed_form", "map_limit_numeric"});
  double worst_exact = 0, worst_map = 0;
  for (double e : es) {
    BallModel model;
    model.restitution = e;
    model.validate();
    const double exact = analytic::exact_stability_limit_gamma(model, request.ball_n);
    const double map = analytic::map_stability_limit_gamma(model, request.ball_n);
    const double exact_numeric = numeric_edge(model, request.ball_n, BallDynamics::kExact, kOmega);
    const double map_numeric =
        numeric_edge(model, request.ball_n, BallDynamics::kSmallAmplitudeMap, kOmega);
    if (!std::isnan(exact_numeric))
      worst_exact = std::max(worst_exact, std::abs(exact_numeric / exact - 1.0));
    if (!std::isnan(map_numeric)) worst_map = std::max(worst_map, std::abs(map_numeric / map - 1.0));
    table.add_row().add(e).add(analytic::existence_gamma(model, request.ball_n)).add(exact)
        .add(exact_numeric).add(map).add(map_numeric);
  }
  Json report{{"command", "analytic region"}};
  report["parameters"] = {{"figure", "ball"}, {"n", request.ball_n}};
  add_quantity(report, "largest |numeric / closed - 1|, exact model", worst_exact, "", "(3.17)");
  add_quantity(report, "largest |numeric / closed - 1|, small-amplitude map", worst_map, "", "(6.43)");
  const std::string stem = "ball_window";
  const auto csv = dir / (stem + ".csv");
  report::write_file_atomically(csv, table.to_string());
  report["files"].push_back(csv.string());
  if (request.skip_plot) return report;
  report::GnuplotFigure figure;
  figure.title = "Stable window of the period-" + std::to_string(request.ball_n) +
                 " bouncing ball: exact model (3.17) and small-amplitude map";
  figure.x_label = "coefficient of restitution e";
  figure.y_label = "Gamma = A omega^2 / g";
  figure.settings = {"set xrange [0:1]"};
  const std::string file = "'" + stem + ".csv' skip 1";
  figure.plot_command =
      "plot " + file + " using 1:2 with lines lw 2 lc rgb 'black' title 'existence', \\\n     " +
      file + " using 1:3 with lines lw 2 lc rgb '#d62728' title 'period doubling, exact (3.17)', \\\n     " +
      file + " using 1:4 every 5 with points pt 6 lc rgb '#d62728' title 'exact, numeric', \\\n     " +
      file + " using 1:5 with lines lw 2 dt 2 lc rgb '#1f77b4' title 'period doubling, map (+1)', \\\n     " +
      file + " using 1:6 every 5 with points pt 4 lc rgb '#1f77b4' title 'map, numeric'";
  report::render_figure(figure, dir, stem);
  report["files"].push_back((dir / (stem + ".png")).string());
  report["files"].push_back((dir / (stem + ".svg")).string());
  return report;
}

}  // namespace wiper::cli

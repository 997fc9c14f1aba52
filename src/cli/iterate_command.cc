// `wiper analytic iterate`: a model iterated impact by impact from a perturbed
// fixed point, written to impacts.csv, with the observed convergence rate beside
// the spectral radius of the linearisation.

#include <cmath>
#include <iostream>
#include <memory>

#include "analytic/return_map.h"
#include "cli/analysis_report.h"
#include "cli/analytic_commands.h"
#include "cli/ball_report.h"
#include "cli/exit_codes.h"
#include "cli/iterate_request.h"
#include "core/parameter_error.h"
#include "core/units.h"
#include "report/atomic_file.h"
#include "report/csv_table.h"
#include "report/gnuplot_figure.h"

namespace wiper::cli {

namespace {

using analytic::Actuation;
using analytic::OrbitReturnMap;

// The error against the return number on a log scale, beside the decay that
// the spectral radius predicts from the same start.
void draw_convergence(const IterateOutcome& outcome, const std::filesystem::path& dir,
                      int error_column) {
  report::GnuplotFigure figure;
  figure.title = "Distance to the fixed point, return by return";
  figure.x_label = "return k";
  figure.y_label = "relative error";
  figure.settings = {"set logscale y", "set format y '%.0e'"};
  const std::string column = std::to_string(error_column);
  figure.plot_command = "plot 'impacts.csv' skip 1 using 1:" + column +
                        " with linespoints pt 7 ps 0.4 lc rgb 'black' title 'iterated model', " +
                        format_number(outcome.initial_error) + "*" +
                        format_number(outcome.spectral_radius) +
                        "**x with lines dt 2 lc rgb '#d62728' title 'spectral radius^k'";
  report::render_figure(figure, dir, "convergence");
}

}  // namespace

double contraction_rate(const std::vector<double>& errors) {
  constexpr double kRoundingLevel = 1e-11;
  size_t last = errors.size();
  while (last > 0 && !(errors[last - 1] > kRoundingLevel)) --last;
  if (last < 4) return NAN;
  const size_t end = last - 1, begin = end / 2;
  if (!(errors[begin] > 0.0)) return NAN;
  return std::pow(errors[end] / errors[begin], 1.0 / static_cast<double>(end - begin));
}

IterateOutcome iterate_wedge(const IterateRequest& request) {
  const ModelOptions& options = request.model;
  const analytic::WedgeModel model = options.wedge_model();
  const Actuation actuation =
      options.kind == ModelKind::kRotational ? Actuation::kRotational : Actuation::kLinear;
  const analytic::SinusoidalOrbit orbit = analytic::sinusoidal_orbit(
      model, actuation, options.label(), options.amplitude(), options.omega_radps, options.rho);
  const bool symmetric = options.label().is_period_one() && orbit.kinematics.rho == 1.0;
  const OrbitReturnMap map(model, orbit, symmetric ? 1 : 2);
  const Eigen::Vector4d fixed = map.fixed_point();
  const double scale = fixed.head<3>().cwiseAbs().maxCoeff();
  Eigen::Vector4d x = fixed + Eigen::Vector4d::Constant(request.perturbation * scale);

  IterateOutcome outcome;
  report::CsvTable table({"return", "t_s", "Vr_mps", "Vn_mps", "R_m", "phase_deg", "error"});
  outcome.spectral_radius = map.jacobian().allFinite()
                                ? analytic::analyse_spectrum(map.jacobian()).spectral_radius
                                : NAN;
  std::vector<double> errors;
  for (int k = 0; k <= request.returns; ++k) {
    const analytic::WedgeMapState state = map.to_state(x);
    const double error = (x - fixed).norm() / scale;
    errors.push_back(error);
    // The time of the k-th return, measured on the orbit's own clock.
    const double period = symmetric ? orbit.kinematics.flight_right_s
                                    : orbit.kinematics.flight_right_s + orbit.kinematics.flight_left_s;
    table.add_row().add(k).add(state.t_s + k * period).add(state.Vr).add(state.Vn).add(state.R)
        .add(rad_to_deg(x[3])).add(error);
    if (k == request.returns) break;
    const auto result = map.apply(x);
    if (result.status != analytic::MapStatus::kOk) {
      outcome.lost_reason = std::string("the puck left the map's domain after return ") +
                            std::to_string(k) + ": " + analytic::to_string(result.status);
      break;
    }
    x = result.x;
  }
  outcome.impacts_csv = table.to_string();
  outcome.initial_error = errors.front();
  outcome.final_error = errors.back();
  outcome.observed_rate = contraction_rate(errors);
  outcome.returns_done = static_cast<int>(errors.size()) - 1;
  outcome.steps_per_return = symmetric ? 1 : 2;
  return outcome;
}

void register_iterate(CLI::App& analytic, std::function<int()>& action) {
  auto request = std::make_shared<IterateRequest>();
  auto json = std::make_shared<bool>(false);
  CLI::App* command = analytic.add_subcommand(
      "iterate", "Iterate a model from a perturbed fixed point; write impacts.csv");
  add_model_options(*command, request->model);
  command->add_option("--returns", request->returns, "returns to the orbit's first edge")
      ->capture_default_str();
  command->add_option("--perturbation", request->perturbation,
                      "initial offset of every scaled coordinate, relative to the state's size")
      ->capture_default_str();
  command->add_option("--out", request->out_dir, "output directory")->capture_default_str();
  command->add_flag("--no-plot", request->skip_plot, "write the CSV only");
  command->add_flag("--json", *json, "print machine-readable JSON instead of tables");
  command->callback([&action, request, json] {
    action = [request, json] {
      require_in_range("returns", request->returns, 1, 100000000, Bound::kClosed, Bound::kClosed);
      require_in_range("perturbation", request->perturbation, 0.0, 0.5, Bound::kClosed,
                       Bound::kClosed);
      report::ensure_directory(request->out_dir);
      const ModelKind kind = request->model.kind;
      const IterateOutcome outcome = is_ball(kind)                ? iterate_ball(*request)
                                     : kind == ModelKind::kPlanar ? iterate_planar(*request)
                                                                  : iterate_wedge(*request);
      const auto csv_path = request->out_dir / "impacts.csv";
      report::write_file_atomically(csv_path, outcome.impacts_csv);
      Json report{{"command", "analytic iterate"}};
      report["parameters"] = {{"model", to_string(request->model.kind)},
                              {"returns", request->returns},
                              {"perturbation", request->perturbation}};
      add_quantity(report, "returns computed", outcome.returns_done, "", "");
      add_quantity(report, "impacts per return", outcome.steps_per_return, "", "");
      add_quantity(report, "initial error", outcome.initial_error, "relative", "");
      add_quantity(report, "final error", outcome.final_error, "relative", "");
      add_quantity(report, "observed contraction per return", outcome.observed_rate, "", "");
      add_quantity(report, "spectral radius of the linearisation", outcome.spectral_radius, "",
                   "Jacobian by finite differences");
      for (const auto& [name, value, unit] : outcome.extra)
        add_quantity(report, name, value, unit, "");
      report["outcome"] = outcome.lost_reason.empty() ? "completed" : "lost";
      if (!outcome.lost_reason.empty()) report["reason"] = outcome.lost_reason;
      report["files"].push_back(csv_path.string());
      if (!request->skip_plot) {
        draw_convergence(outcome, request->out_dir, outcome.error_column);
        for (const char* ext : {".png", ".svg"})
          report["files"].push_back((request->out_dir / (std::string("convergence") + ext)).string());
      }
      std::cout << (*json ? report.dump(2) + "\n" : render_text(report));
      if (!outcome.lost_reason.empty()) {
        std::cerr << "wiper: " << outcome.lost_reason << "\n";
        return kExitPuckLost;
      }
      return kExitOk;
    };
  });
}

}  // namespace wiper::cli

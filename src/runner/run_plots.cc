#include "runner/run_plots.h"

#include <cmath>

#include "core/parameter_error.h"
#include "report/gnuplot_figure.h"

namespace wiper::runner {

namespace {

// The first line of each file names its columns: the plots look them up by
// name (docs/recording.md), so files may gain columns.
const char* kDataSettings = "set datafile separator comma\nset datafile missing 'nan'\nset datafile columnheaders";

// A horizontal line at `value` across the plot, or nothing when it is NaN.
std::string level(double value, const std::string& title, const std::string& colour) {
  if (!std::isfinite(value)) return "";
  return std::string(", ").append(format_number(value)).append(" with lines dt 2 lc rgb '").append(colour)
      .append("' title '").append(title).append("'");
}

void draw_flights(const std::filesystem::path& dir, const ScenarioRun& run, bool reference) {
  report::GnuplotFigure figure;
  figure.title = "Flight times between successive true impacts";
  figure.x_label = "impact k";
  figure.y_label = "flight time [s]";
  figure.settings = {kDataSettings, "set key outside bottom center horizontal"};
  // The flight ending at true impact k is t_k - t_(k-1): rows are in k order.
  std::string plot =
      "prev = NaN\nplot 'impacts.csv' using \"k\":(strcol(\"source\") eq 'true' ? "
      "(d = column(\"t_s\") - prev, prev = column(\"t_s\"), d) : 1/0) "
      "with points pt 7 ps 0.6 lc rgb 'black' title 'simulated'";
  if (reference)
    plot.append(", 'reference.csv' using \"k\":\"reference_flight_s\" with steps lc rgb '#d62728' title 'reference'");
  const SteadyState& st = run.steady;
  const bool two_flights = std::isfinite(st.predicted_flight_after_s[0]) && std::isfinite(st.predicted_flight_after_s[1]) &&
                           std::abs(st.predicted_flight_after_s[0] - st.predicted_flight_after_s[1]) > 1e-9;
  if (two_flights) {
    plot.append(level(st.predicted_flight_after_s[0], "orbit: after a right impact", "#1f77b4"));
    plot.append(level(st.predicted_flight_after_s[1], "orbit: after a left impact", "#2ca02c"));
  } else {
    plot.append(level(st.predicted_flight_s, "orbit (analytic)", "#1f77b4"));
  }
  figure.plot_command = plot;
  report::render_figure(figure, dir, "flights");
}

void draw_positions(const std::filesystem::path& dir, const ScenarioRun& run) {
  report::GnuplotFigure figure;
  figure.title = "Where each impact hit its arm";
  figure.x_label = "impact k";
  figure.y_label = run.scenario.plant.kind == PlantKind::kBall ? "paddle height at impact [m]"
                                                               : "contact distance from the pivot [m]";
  figure.settings = {kDataSettings, "set key outside bottom center horizontal"};
  const bool ball = run.scenario.plant.kind == PlantKind::kBall;
  // The ball's column is the paddle's position at the impact.
  const std::string column = ball ? "arm_position" : "contact_position_m";
  const auto on_arm = [&column](const char* arm) {
    return std::string("'impacts.csv' using \"k\":(strcol(\"source\") eq 'true' && column(\"arm\") == ")
        .append(arm).append(" ? column(\"").append(column).append("\") : 1/0)");
  };
  std::string plot = "plot ";
  plot.append(on_arm("0")).append(" with points pt 7 ps 0.6 lc rgb '#1f77b4' title '")
      .append(ball ? "paddle" : "right arm").append("'");
  if (!ball) plot.append(", ").append(on_arm("1")).append(" with points pt 5 ps 0.6 lc rgb '#2ca02c' title 'left arm'");
  plot.append(level(run.steady.predicted_position_m[0], ball ? "orbit" : "orbit: right", "#1f77b4"));
  if (!ball) plot.append(level(run.steady.predicted_position_m[1], "orbit: left", "#2ca02c"));
  figure.plot_command = plot;
  report::render_figure(figure, dir, "impact_positions");
}

void draw_arms(const std::filesystem::path& dir, const ScenarioRun& run) {
  const bool wiper = run.scenario.plant.kind == PlantKind::kWiper;
  const bool ball = run.scenario.plant.kind == PlantKind::kBall;
  report::GnuplotFigure figure;
  figure.title = ball ? "The paddle's position" : "The arms' positions (intrinsic: positive closes the wedge)";
  figure.x_label = "time [s]";
  figure.y_label = wiper ? "arm rotation [deg]" : "position along the normal [m]";
  figure.settings = {kDataSettings, "set key outside bottom center horizontal"};
  const std::string scale = wiper ? "*180/pi" : "";
  std::string plot = "plot 'trajectory.csv' using \"t_s\":(column(\"arm0\")";
  plot.append(scale).append(") with lines lc rgb '#1f77b4' title '").append(ball ? "paddle" : "right arm").append("'");
  if (!ball)
    plot.append(", 'trajectory.csv' using \"t_s\":(column(\"arm1\")")
        .append(scale).append(") with lines lc rgb '#2ca02c' title 'left arm'");
  figure.plot_command = plot;
  report::render_figure(figure, dir, "arms");
}

}  // namespace

void draw_run_plots(const std::filesystem::path& dir, const ScenarioRun& run, const PlotInputs& inputs) {
  if (run.result.true_impacts.size() >= 2) {
    draw_flights(dir, run, inputs.reference);
    draw_positions(dir, run);
  }
  if (inputs.trajectory) draw_arms(dir, run);
}

}  // namespace wiper::runner

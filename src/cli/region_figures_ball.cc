// `wiper analytic region --figure ball`: the stable window of the period-n
// bouncing ball, closed forms (3.17) beside their numeric edges.

#include "cli/region_figures.h"

#include <cmath>
#include <stdexcept>

#include "analytic/ball_orbits.h"
#include "core/parameter_error.h"
#include "core/units.h"
#include "report/atomic_file.h"
#include "report/csv_table.h"
#include "report/gnuplot_figure.h"

namespace wiper::cli {

namespace {

using analytic::BallDynamics;
using analytic::BallModel;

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

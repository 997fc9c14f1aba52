#include "cli/region_figures.h"

#include <cmath>
#include <string>

#include "analytic/stability_figures.h"
#include "analytic/wedge_orbits.h"
#include "core/parameter_error.h"
#include "core/units.h"
#include "report/atomic_file.h"
#include "report/csv_table.h"
#include "report/gnuplot_figure.h"

namespace wiper::cli {

namespace {

using analytic::OrbitLabel;

const char* figure_name(RegionFigure figure) {
  switch (figure) {
    case RegionFigure::kFig65a: return "fig6_5a";
    case RegionFigure::kFig65b: return "fig6_5b";
    case RegionFigure::kFig66: return "fig6_6";
    case RegionFigure::kFig68: return "fig6_8";
    case RegionFigure::kBall: return "ball";
  }
  return "region";
}

std::vector<double> e_values_or(const RegionRequest& request, std::vector<double> defaults) {
  const std::vector<double>& values = request.e_values.empty() ? defaults : request.e_values;
  for (double e : values) require_in_range("e", e, 0.0, 1.0, Bound::kClosed, Bound::kClosed);
  return values;
}

double gravity(const RegionRequest& request) {
  require_in_range("incline_deg", request.incline_deg, 0.0, 90.0, Bound::kOpen, Bound::kClosed,
                   "deg");
  return table_gravity(deg_to_rad(request.incline_deg));
}

// Degrees that went through radians and back, rounded to a nano-degree so that
// grid values print as typed (7.43, not 7.429999999999999).
double tidy_degrees(double radians) { return std::round(rad_to_deg(radians) * 1e9) / 1e9; }

std::string e_filter(int e_column, double e) {
  return "($" + std::to_string(e_column) + "==" + format_number(e) + ")";
}

// The gnuplot color of the i-th series (the same in every figure).
std::string color(size_t i) {
  static const char* palette[] = {"#000000", "#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e"};
  return std::string("rgb \"") + palette[i % 6] + "\"";
}

void write_csv(const std::filesystem::path& path, const report::CsvTable& table, Json& report) {
  report::write_file_atomically(path, table.to_string());
  report["files"].push_back(path.string());
}

void draw(const RegionRequest& request, const report::GnuplotFigure& figure,
          const std::filesystem::path& dir, const std::string& stem, Json& report) {
  if (request.skip_plot) return;
  report::render_figure(figure, dir, stem);
  report["files"].push_back((dir / (stem + ".png")).string());
  report["files"].push_back((dir / (stem + ".svg")).string());
}

}  // namespace

Json compute_region(const RegionRequest& request) {
  require_in_range("samples", request.samples, 10, 100000, Bound::kClosed, Bound::kClosed);
  const std::filesystem::path dir =
      request.out_dir.empty() ? std::filesystem::path("out") / ("region-" + std::string(figure_name(request.figure)))
                              : request.out_dir;
  report::ensure_directory(dir);
  if (request.exact) {
    if (request.figure == RegionFigure::kFig65a || request.figure == RegionFigure::kFig65b)
      return exact_theta_region(request, dir);
    if (request.figure == RegionFigure::kFig68) return exact_period_two_region(request, dir);
    throw ParameterError("model", "planar", "rotational for figures 6.6 and ball",
                         "the exact planar model's regions exist for 6.5a, 6.5b and 6.8");
  }
  switch (request.figure) {
    case RegionFigure::kFig65a:
    case RegionFigure::kFig65b: return wedge_theta_region(request, dir);
    case RegionFigure::kFig66: return square_wedge_region(request, dir);
    case RegionFigure::kFig68: return period_two_region(request, dir);
    case RegionFigure::kBall: return ball_region(request, dir);
  }
  return {};
}

Json wedge_theta_region(const RegionRequest& request, const std::filesystem::path& dir) {
  const bool first = request.figure == RegionFigure::kFig65a;
  const OrbitLabel label = first ? OrbitLabel{1, 1} : OrbitLabel{3, 2};
  const std::vector<double> es = e_values_or(request, {0.0, 0.5, 0.7, 0.9});
  analytic::ScanSettings settings;
  settings.samples = request.samples;
  settings.max_amplitude = deg_to_rad(90.0);
  const analytic::ThetaGrid thetas{1.0, 89.0, request.theta_step_deg.value_or(1.0)};
  const auto rows = analytic::theta_region(label, es, thetas, gravity(request), settings);

  Json report{{"command", "analytic region"}};
  const std::string stem = figure_name(request.figure);
  report["parameters"] = {{"figure", first ? "6.5a" : "6.5b"}, {"n", label.n}, {"m", label.m},
                          {"theta_step_deg", thetas.step_deg}, {"samples", request.samples}};
  report::CsvTable table({"e", "theta_deg", "minimum_amplitude_deg", "stable_low_deg",
                          "stable_high_deg"});
  for (double e : es) {
    double theta_low = NAN, theta_high = NAN;
    for (const auto& row : rows) {
      if (row.e != e) continue;
      const double theta_deg = row.theta_deg;
      const double minimum_deg = rad_to_deg(row.scan.minimum_amplitude);
      if (row.scan.stable.empty()) table.add_row().add(e).add(theta_deg).add(minimum_deg).add(NAN).add(NAN);
      for (const auto& interval : row.scan.stable) {
        table.add_row().add(e).add(theta_deg).add(minimum_deg).add(rad_to_deg(interval.low))
            .add(rad_to_deg(interval.high));
        if (std::isnan(theta_low)) theta_low = theta_deg;
        theta_high = theta_deg;
      }
    }
    add_quantity(report, "e = " + format_number(e) + ": smallest theta with a stable A", theta_low,
                 "deg", "Fig. 6.5");
    add_quantity(report, "e = " + format_number(e) + ": largest theta with a stable A", theta_high,
                 "deg", "Fig. 6.5");
  }
  write_csv(dir / (stem + ".csv"), table, report);

  report::GnuplotFigure figure;
  figure.title = "Stability of the (" + std::to_string(label.n) + "," + std::to_string(label.m) +
                 ") period-one orbit, rotational actuation (map B~, 6.60)";
  figure.x_label = "impact angle theta [deg]";
  figure.y_label = "amplitude A [deg]";
  figure.settings = {"set xrange [0:90]", "set yrange [0:60]"};
  std::string plot = "plot ";
  for (size_t i = 0; i < es.size(); ++i) {
    const std::string f = e_filter(1, es[i]), file = "'" + stem + ".csv' skip 1";
    plot += std::string(i ? ", \\\n     " : "") + file + " using 2:(" + f + "?$4:1/0) with lines lw 2 lc " +
            color(i) + " title 'e = " + format_number(es[i]) + ": stable from', " + file +
            " using 2:(" + f + "?$5:1/0) with lines lw 2 dt 2 lc " + color(i) + " title '... to', " +
            file + " using 2:(" + f + "?$3:1/0) with lines lw 1 dt 3 lc " + color(i) +
            " title 'physical minimum (6.58)'";
  }
  figure.plot_command = plot;
  draw(request, figure, dir, stem, report);
  return report;
}

Json square_wedge_region(const RegionRequest& request, const std::filesystem::path& dir) {
  const std::vector<OrbitLabel> labels{{1, 1}, {2, 1}, {3, 1}, {3, 2}, {4, 2}};
  std::vector<double> default_es;
  for (int i = 0; i <= 99; ++i) default_es.push_back(i / 100.0);
  const std::vector<double> es = e_values_or(request, default_es);
  analytic::ScanSettings settings;
  settings.samples = request.samples;
  settings.max_amplitude = deg_to_rad(60.0);
  const auto rows = analytic::square_region(labels, es, gravity(request), settings);

  Json report{{"command", "analytic region"}};
  report["parameters"] = {{"figure", "6.6"}, {"theta_deg", 45.0}, {"rho", 1.0},
                          {"samples", request.samples}};
  report::CsvTable table({"n", "m", "e", "rotational_low_deg", "rotational_high_deg",
                          "double_ball_low_deg", "double_ball_high_deg"});
  for (const OrbitLabel label : labels) {
    double smallest_e = NAN;
    for (const auto& row : rows) {
      if (row.label.n != label.n || row.label.m != label.m) continue;
      const double low = row.rotational.stable.empty() ? NAN : rad_to_deg(row.rotational.stable.front().low);
      const double high = row.rotational.stable.empty() ? NAN : rad_to_deg(row.rotational.stable.front().high);
      if (!row.rotational.stable.empty() && std::isnan(smallest_e)) smallest_e = row.e;
      table.add_row().add(label.n).add(label.m).add(row.e).add(low).add(high)
          .add(rad_to_deg(row.double_ball.low)).add(rad_to_deg(row.double_ball.high));
    }
    add_quantity(report, "(" + std::to_string(label.n) + "," + std::to_string(label.m) +
                             "): smallest e with a stable A (rotational)",
                 smallest_e, "", "Fig. 6.6");
  }
  const std::string stem = figure_name(request.figure);
  write_csv(dir / (stem + ".csv"), table, report);

  report::GnuplotFigure figure;
  figure.title = "Square wedge (theta = 45 deg): rotational B~^2 (solid) and double ball (6.43) (dashed)";
  figure.x_label = "coefficient of restitution e";
  figure.y_label = "amplitude A [deg]";
  figure.width_px = 1200;
  figure.height_px = 800;
  figure.settings = {"set xrange [0:1]", "set yrange [0:40]"};
  std::string plot = "plot ";
  for (size_t i = 0; i < labels.size(); ++i) {
    const std::string f = "($1==" + std::to_string(labels[i].n) + "&&$2==" + std::to_string(labels[i].m) + ")";
    const std::string file = "'" + stem + ".csv' skip 1", name = "(" + std::to_string(labels[i].n) + "," + std::to_string(labels[i].m) + ")";
    plot += std::string(i ? ", \\\n     " : "") + file + " using 3:(" + f + "?$4:1/0) with lines lw 2 lc " +
            color(i) + " title '" + name + " rotational', " + file + " using 3:(" + f +
            "?$5:1/0) with lines lw 2 lc " + color(i) + " notitle, " + file + " using 3:(" + f +
            "?$6:1/0) with lines dt 2 lc " + color(i) + " title '" + name + " double ball', " +
            file + " using 3:(" + f + "?$7:1/0) with lines dt 2 lc " + color(i) + " notitle";
  }
  figure.plot_command = plot;
  draw(request, figure, dir, stem, report);
  return report;
}

Json period_two_region(const RegionRequest& request, const std::filesystem::path& dir) {
  const OrbitLabel label{2, 1};
  const std::vector<double> es = e_values_or(request, {0.5, 0.7});
  const analytic::ThetaGrid thetas{38.0, 50.0, request.theta_step_deg.value_or(0.25)};
  const double step = request.amplitude_step_deg.value_or(0.1);
  require_in_range("amplitude_step_deg", step, 0.0, 18.0, Bound::kOpen, Bound::kClosed, "deg");
  std::vector<double> amplitudes;
  for (int i = 0; 2.0 + i * step <= 20.0 + 1e-9; ++i) amplitudes.push_back(deg_to_rad(2.0 + i * step));
  const auto cells = analytic::period_two_cells(label, es, thetas, amplitudes, gravity(request));

  Json report{{"command", "analytic region"}};
  report["parameters"] = {{"figure", "6.8"}, {"n", 2}, {"m", 1}, {"theta_step_deg", thetas.step_deg},
                          {"amplitude_step_deg", step}};
  report::CsvTable table({"e", "theta_deg", "amplitude_deg", "exists", "rho", "spectral_radius", "stable"});
  for (double e : es) {
    int stable_cells = 0;
    for (const auto& cell : cells) {
      if (cell.e != e) continue;
      stable_cells += cell.stable ? 1 : 0;
      table.add_row().add(e).add(cell.theta_deg).add(tidy_degrees(cell.amplitude_rad))
          .add(cell.exists ? 1 : 0).add(cell.exists ? cell.rho : NAN)
          .add(cell.exists ? cell.spectral_radius : NAN).add(cell.stable ? 1 : 0);
    }
    add_quantity(report, "e = " + format_number(e) + ": stable cells", stable_cells, "", "Fig. 6.8");
  }
  const std::string stem = figure_name(request.figure);
  write_csv(dir / (stem + ".csv"), table, report);
  // The existence limit of each column, on the arccos domain's edge (not sampled).
  report::CsvTable limits({"e", "theta_deg", "existence_limit_deg", "rho_at_limit"});
  for (double e : es) {
    for (double theta_deg : thetas.values_deg()) {
      analytic::WedgeModel model;
      model.theta_rad = deg_to_rad(theta_deg);
      model.restitution = e;
      model.g_mps2 = gravity(request);
      const auto limit = analytic::phase_relation_existence_limit(
          model, analytic::Actuation::kRotational, label, 1.1 * kPi);
      limits.add_row().add(e).add(theta_deg).add(limit ? rad_to_deg(limit->amplitude) : NAN)
          .add(limit ? limit->rho : NAN);
    }
  }
  write_csv(dir / (stem + "_existence.csv"), limits, report);

  report::GnuplotFigure figure;
  figure.title = "Stable (2,1) period-two orbits, rotational actuation (B~^2), rho from (6.52)";
  figure.x_label = "impact angle theta [deg]";
  figure.y_label = "amplitude A [deg]";
  figure.settings = {"set xrange [37.5:50.5]", "set yrange [2:20]",
                     "set object 1 rect center 43,7.45 size 0.3,0.3 fc rgb 'white' fs solid border lc rgb 'black' front",
                     "set label 1 'lab (43 deg, 7.45 deg)' at 43.4,6.9 front"};
  std::string plot = "plot ";
  for (size_t i = 0; i < es.size(); ++i) {
    const std::string file = "'" + stem + ".csv' skip 1";
    plot += std::string(i ? ", " : "") + file + " using 2:((" + e_filter(1, es[i]) + "&&$7==1)?$3:1/0) with points pt 7 ps 0.5 lc " + (i == 0 ? std::string("rgb 'black'") : std::string("rgb '#999999'")) +
            " title 'stable, e = " + format_number(es[i]) + "'";
    plot += ", '" + stem + "_existence.csv' skip 1 using 2:(" + e_filter(1, es[i]) +
            "?$3:1/0) with lines dt 3 lc " + (i == 0 ? std::string("rgb 'black'") : std::string("rgb '#999999'")) +
            " title 'orbit exists above, e = " + format_number(es[i]) + "'";
  }
  figure.plot_command = plot;
  draw(request, figure, dir, stem, report);
  return report;
}

}  // namespace wiper::cli

// `wiper analytic region 6.5a|6.5b|6.8 --model planar`: the exact planar
// model's stability region (analytic/planar_region.h) drawn over B~'s.

#include <cmath>
#include <string>

#include "analytic/planar_region.h"
#include "analytic/stability_figures.h"
#include "cli/region_figures.h"
#include "core/parameter_error.h"
#include "core/units.h"
#include "report/atomic_file.h"
#include "report/csv_table.h"
#include "report/gnuplot_figure.h"

namespace wiper::cli {

namespace {

using analytic::OrbitLabel;
using analytic::PlanarModel;

PlanarModel planar_model(const RegionRequest& request, double theta_deg, double e, double g) {
  PlanarModel model;
  model.geometry.theta_rad = deg_to_rad(theta_deg);
  model.geometry.puck_radius_m = request.puck_radius_m;
  model.geometry.pivot_separation_m = request.pivot_separation_m;
  model.geometry.edge_length_m = request.arm_length_m;
  model.restitution = e;
  model.g_mps2 = g;
  model.validate();
  return model;
}

double gravity_of(const RegionRequest& request) {
  require_in_range("incline_deg", request.incline_deg, 0.0, 90.0, Bound::kOpen, Bound::kClosed,
                   "deg");
  return table_gravity(deg_to_rad(request.incline_deg));
}

std::vector<double> e_values_or(const RegionRequest& request, std::vector<double> defaults) {
  const std::vector<double>& values = request.e_values.empty() ? defaults : request.e_values;
  for (double e : values) require_in_range("e", e, 0.0, 1.0, Bound::kClosed, Bound::kClosed);
  return values;
}

std::string geometry_text(const RegionRequest& request) {
  return "r = " + format_number(request.puck_radius_m) + " m, d = " +
         format_number(request.pivot_separation_m) + " m, L = " +
         format_number(request.arm_length_m) + " m";
}

Json parameters(const RegionRequest& request, const std::string& figure, double omega) {
  return {{"figure", figure},
          {"model", "planar"},
          {"puck_radius_m", request.puck_radius_m},
          {"pivot_separation_m", request.pivot_separation_m},
          {"arm_length_m", request.arm_length_m},
          {"omega_radps", omega}};
}

void finish(const RegionRequest& request, const report::CsvTable& table,
            const report::GnuplotFigure& figure, const std::filesystem::path& dir,
            const std::string& stem, Json& report) {
  const std::filesystem::path csv = dir / (stem + ".csv");
  report::write_file_atomically(csv, table.to_string());
  report["files"].push_back(csv.string());
  if (request.skip_plot) return;
  report::render_figure(figure, dir, stem);
  report["files"].push_back((dir / (stem + ".png")).string());
  report["files"].push_back((dir / (stem + ".svg")).string());
}

}  // namespace

Json exact_theta_region(const RegionRequest& request, const std::filesystem::path& dir) {
  const bool first = request.figure == RegionFigure::kFig65a;
  const OrbitLabel label = first ? OrbitLabel{1, 1} : OrbitLabel{3, 2};
  const std::vector<double> es = e_values_or(request, {0.5, 0.7, 0.9});
  const double omega = request.omega_radps.value_or(1.1 * kPi);
  require_positive("omega", omega, "rad/s");
  require_in_range("exact_samples", request.exact_samples, 4, 10000, Bound::kClosed,
                   Bound::kClosed);
  const double g = gravity_of(request);
  const analytic::ThetaGrid thetas{5.0, 85.0, request.theta_step_deg.value_or(2.5)};
  analytic::ScanSettings map_settings;
  map_settings.samples = request.samples;
  map_settings.max_amplitude = deg_to_rad(60.0);
  const auto map_rows = analytic::theta_region(label, es, thetas, g, map_settings);
  analytic::PlanarScanSettings exact_settings;
  exact_settings.samples = request.exact_samples;
  exact_settings.max_amplitude = map_settings.max_amplitude;

  Json report{{"command", "analytic region"}};
  report["parameters"] = parameters(request, first ? "6.5a" : "6.5b", omega);
  report["parameters"]["theta_step_deg"] = thetas.step_deg;
  report::CsvTable table({"e", "theta_deg", "model", "minimum_amplitude_deg", "stable_low_deg",
                          "stable_high_deg"});
  const auto add_rows = [&](double e, double theta, int model, const analytic::AmplitudeScan& scan) {
    const double minimum = rad_to_deg(scan.minimum_amplitude);
    if (scan.stable.empty()) table.add_row().add(e).add(theta).add(model).add(minimum).add(NAN).add(NAN);
    for (const auto& interval : scan.stable)
      table.add_row().add(e).add(theta).add(model).add(minimum).add(rad_to_deg(interval.low))
          .add(rad_to_deg(interval.high));
  };
  for (double e : es) {
    int agree = 0, cells = 0;
    double widest_gap = 0;
    // Each (e, model) series contiguous, so that gnuplot draws it as one line.
    for (const auto& row : map_rows)
      if (row.e == e) add_rows(e, row.theta_deg, 0, row.scan);
    for (const auto& row : map_rows) {
      if (row.e != e) continue;
      const PlanarModel model = planar_model(request, row.theta_deg, e, g);
      const analytic::AmplitudeScan exact =
          analytic::planar_stable_amplitudes(model, label, exact_settings, omega);
      add_rows(e, row.theta_deg, 1, exact);
      ++cells;
      const bool map_stable = !row.scan.stable.empty(), exact_stable = !exact.stable.empty();
      agree += map_stable == exact_stable ? 1 : 0;
      if (map_stable && exact_stable)
        widest_gap = std::max(widest_gap, rad_to_deg(exact.stable.back().high -
                                                     row.scan.stable.back().high));
    }
    add_quantity(report, "e = " + format_number(e) + ": thetas where B~ and exact agree on having a stable A",
                 agree, "of " + std::to_string(cells), "");
    add_quantity(report, "e = " + format_number(e) + ": largest upper edge, exact minus B~",
                 widest_gap, "deg", "");
  }

  report::GnuplotFigure figure;
  figure.title = "(" + std::to_string(label.n) + "," + std::to_string(label.m) +
                 ") orbit: exact planar model (thick; " + geometry_text(request) +
                 ") over B~ (thin)";
  figure.x_label = "impact angle theta [deg]";
  figure.y_label = "amplitude A [deg]";
  figure.settings = {"set xrange [0:90]", "set yrange [0:60]"};
  const std::string stem = std::string(first ? "fig6_5a" : "fig6_5b") + "_exact";
  const std::string file = "'" + stem + ".csv' skip 1";
  static const char* palette[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#000000"};
  std::string plot = "plot ";
  for (size_t i = 0; i < es.size(); ++i) {
    const std::string lc = std::string(" lc rgb \"") + palette[i % 6] + "\"";
    for (int model : {0, 1}) {
      const std::string f = "($1==" + format_number(es[i]) + "&&$3==" + std::to_string(model) + ")";
      const std::string style = model == 1 ? " with linespoints pt 7 ps 0.4 lw 2" : " with lines lw 1 dt 2";
      const std::string name = std::string(model == 1 ? "exact" : "B~") + ", e = " + format_number(es[i]);
      plot += std::string(plot.size() > 5 ? ", \\\n     " : "") + file + " using 2:(" + f + "?$5:1/0)" +
              style + lc + " title '" + name + "', " + file + " using 2:(" + f + "?$6:1/0)" + style +
              lc + " notitle";
    }
  }
  figure.plot_command = plot;
  finish(request, table, figure, dir, stem, report);
  return report;
}

Json exact_period_two_region(const RegionRequest& request, const std::filesystem::path& dir) {
  const OrbitLabel label{2, 1};
  const std::vector<double> es = e_values_or(request, {0.5});
  const double omega = request.omega_radps.value_or(6.4);
  require_positive("omega", omega, "rad/s");
  const double g = gravity_of(request);
  const analytic::ThetaGrid thetas{38.0, 50.0, request.theta_step_deg.value_or(0.5)};
  const double step = request.amplitude_step_deg.value_or(0.25);
  require_in_range("amplitude_step_deg", step, 0.0, 18.0, Bound::kOpen, Bound::kClosed, "deg");
  std::vector<double> amplitudes;
  for (int i = 0; 2.0 + i * step <= 20.0 + 1e-9; ++i) amplitudes.push_back(deg_to_rad(2.0 + i * step));
  const auto map_cells = analytic::period_two_cells(label, es, thetas, amplitudes, g);

  Json report{{"command", "analytic region"}};
  report["parameters"] = parameters(request, "6.8", omega);
  report["parameters"]["theta_step_deg"] = thetas.step_deg;
  report["parameters"]["amplitude_step_deg"] = step;
  report::CsvTable table({"e", "theta_deg", "amplitude_deg", "map_exists", "map_spectral_radius",
                          "map_stable", "exact_exists", "exact_spectral_radius", "exact_stable"});
  for (double e : es) {
    int map_stable = 0, exact_stable = 0, agree = 0, cells = 0;
    double previous_theta = NAN;
    Eigen::Vector4d offset = Eigen::Vector4d::Zero();
    for (const auto& cell : map_cells) {
      if (cell.e != e) continue;
      if (cell.theta_deg != previous_theta) offset.setZero();  // a new column of cells
      previous_theta = cell.theta_deg;
      const PlanarModel model = planar_model(request, cell.theta_deg, e, g);
      const auto exact = cell.exists ? analytic::planar_verdict_at(model, label, cell.amplitude_rad,
                                                                   omega, offset)
                                     : std::nullopt;
      if (exact) offset = exact->fixed.x - exact->fixed.map_x;
      const bool exact_is_stable = exact && exact->stable;
      ++cells;
      map_stable += cell.stable ? 1 : 0;
      exact_stable += exact_is_stable ? 1 : 0;
      agree += cell.stable == exact_is_stable ? 1 : 0;
      table.add_row().add(e).add(cell.theta_deg)
          .add(std::round(rad_to_deg(cell.amplitude_rad) * 1e9) / 1e9).add(cell.exists ? 1 : 0)
          .add(cell.exists ? cell.spectral_radius : NAN).add(cell.stable ? 1 : 0)
          .add(exact ? 1 : 0).add(exact ? exact->fixed.spectrum.spectral_radius : NAN)
          .add(exact_is_stable ? 1 : 0);
    }
    const std::string prefix = "e = " + format_number(e) + ": ";
    add_quantity(report, prefix + "stable cells, B~", map_stable, "", "Fig. 6.8");
    add_quantity(report, prefix + "stable cells, exact", exact_stable, "", "");
    add_quantity(report, prefix + "cells where both verdicts agree", agree,
                 "of " + std::to_string(cells), "");
  }

  report::GnuplotFigure figure;
  figure.title = "Stable (2,1): exact model (rings; " + geometry_text(request) + "), B~^2 (dots)";
  figure.x_label = "impact angle theta [deg]";
  figure.y_label = "amplitude A [deg]";
  figure.settings = {"set xrange [37.5:50.5]", "set yrange [2:20]",
                     "set label 1 'lab (43 deg, 7.45 deg)' at 43.4,6.9 front",
                     "set object 1 rect center 43,7.45 size 0.3,0.3 fs empty border lc rgb 'black' front"};
  const std::string stem = "fig6_8_exact";
  const std::string file = "'" + stem + ".csv' skip 1";
  std::string plot = "plot ";
  for (size_t i = 0; i < es.size(); ++i) {
    const std::string f = "$1==" + format_number(es[i]);
    plot += std::string(i ? ", " : "") + file + " using 2:((" + f +
            "&&$6==1)?$3:1/0) with points pt 7 ps 0.4 lc rgb '#777777' title 'B~ stable, e = " +
            format_number(es[i]) + "', " + file + " using 2:((" + f +
            "&&$9==1)?$3:1/0) with points pt 6 ps 0.9 lc rgb '#d62728' title 'exact stable, e = " +
            format_number(es[i]) + "'";
  }
  figure.plot_command = plot;
  finish(request, table, figure, dir, stem, report);
  return report;
}

}  // namespace wiper::cli

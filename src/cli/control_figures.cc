// `wiper control figure 4.5 | 7.1`: closed-loop figures on the analytic
// plants, written as CSV, drawn with gnuplot, summarised as a table or JSON.

#include "cli/control_figures.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "cli/analysis_report.h"
#include "cli/exit_codes.h"
#include "core/parameter_error.h"
#include "core/units.h"
#include "report/atomic_file.h"
#include "report/csv_table.h"
#include "report/gnuplot_figure.h"
#include "analysis/figures/figure_4_5.h"
#include "analysis/figures/figure_7_1.h"

namespace wiper::cli {

namespace {

enum class ControlFigure { kFig45, kFig71 };

struct FigureRequest {
  ControlFigure figure = ControlFigure::kFig45;
  std::filesystem::path out_dir;
  int seeds = 5;
  bool skip_plot = false;
};

void add_file(Json& report, const std::filesystem::path& path) { report["files"].push_back(path.string()); }

void draw(const FigureRequest& request, const report::GnuplotFigure& figure,
          const std::filesystem::path& dir, const std::string& stem, Json& report) {
  if (request.skip_plot) return;
  report::render_figure(figure, dir, stem);
  add_file(report, dir / (stem + ".png"));
  add_file(report, dir / (stem + ".svg"));
}

Json figure_4_5(const FigureRequest& request, const std::filesystem::path& dir) {
  figures::Figure45Options options;
  options.seeds = request.seeds;
  options.validate();
  const auto rows = figures::figure_4_5(options);
  report::CsvTable table({"law", "noise_level", "std_v_over_vstar", "std_spread_over_seeds",
                          "std_g_s_over_vstar2", "seeds", "failed_runs"});
  Json report{{"command", "control figure"}};
  report["parameters"] = {{"figure", "4.5"}, {"seeds", options.seeds}, {"e", options.restitution},
                          {"kappa1", options.kappa1}};
  for (const auto& row : rows) {
    table.add_row().add(figures::to_string(row.law)).add(row.noise_level).add(row.std_velocity)
        .add(row.std_velocity_spread).add(row.std_position).add(row.seeds).add(row.failed_runs);
    if (row.noise_level == options.noise_levels.back())
      add_quantity(report, std::string(figures::to_string(row.law)) + ": std(v/v*) at eps_nl = " +
                               format_number(row.noise_level),
                   row.std_velocity, "", "Fig. 4.5");
  }
  report::write_file_atomically(dir / "fig4_5.csv", table.to_string());
  add_file(report, dir / "fig4_5.csv");
  report::GnuplotFigure figure;
  figure.title = "Blind laws under observer noise (4.24): variability of the post-impact velocity";
  figure.x_label = "noise level eps_nl";
  figure.y_label = "standard deviation of v[k] / v* over 100 impacts";
  const char* styles[] = {"dt 4 lc rgb 'black'", "dt 3 lc rgb 'black'", "lc rgb '#888888'",
                          "dt 2 lc rgb '#888888'"};
  std::string plot = "plot ";
  for (size_t i = 0; i < options.laws.size(); ++i) {
    const std::string name = figures::to_string(options.laws[i]);
    plot += std::string(i ? ", " : "") + "'fig4_5.csv' skip 1 using 2:(strcol(1) eq '" + name +
            "' ? $3 : 1/0) with linespoints lw 2 pt 7 ps 0.5 " + styles[i % 4] + " title '" + name + "'";
  }
  figure.plot_command = plot;
  draw(request, figure, dir, "fig4_5", report);
  return report;
}

void write_figure_7_1_variant(const std::string& name, const figures::Figure71Result& result,
                              report::CsvTable& table, Json& report) {
  for (const auto& point : result.points)
    table.add_row().add(name).add(point.k).add(point.arm == 0 ? "right" : "left").add(point.t_s)
        .add(point.flight_s).add(point.reference_s);
  add_quantity(report, name + ": amplitude", result.amplitude_deg, "deg", "(7.8)");
  add_quantity(report, name + ": impact acceleration, measured", result.impact_acceleration_mps2,
               "m/s^2 (scaled)", "(7.8)");
  add_quantity(report, name + ": gamma_dyn", result.gamma_dyn_mps2, "m/s^2 (scaled)", "(4.21)");
  for (const auto& segment : result.segments) {
    std::string pattern;  // append(): g++ 12 warns falsely (-Wrestrict) on operator+ here
    for (double f : segment.pattern_s)
      pattern.append(pattern.empty() ? "" : "/").append(format_number(std::round(f * 1e4) / 1e4));
    add_quantity(report, name + ": RMS flight error, impacts " + std::to_string(segment.first_impact) +
                             "-" + std::to_string(segment.last_impact) + " (" + pattern + " s)",
                 segment.steady_rms_error_s, "s", "Fig. 7.1");
  }
  report["outcomes"][name] = {{"outcome", closed_loop::to_string(result.outcome)}, {"reason", result.reason}};
}

Json figure_7_1(const FigureRequest& request, const std::filesystem::path& dir) {
  const figures::Figure71Comparison both = figures::run_figure_7_1_both({});
  report::CsvTable table({"variant", "k", "arm", "t_s", "flight_s", "reference_s"});
  Json report{{"command", "control figure"}};
  report["parameters"] = {{"figure", "7.1"}, {"theta_deg", 40.0}, {"omega_radps", 1.1 * kPi},
                          {"kappa_fb", 0.4}, {"e", 0.7}};
  write_figure_7_1_variant("quoted", both.quoted, table, report);
  write_figure_7_1_variant("gamma_dyn", both.gamma_dyn, table, report);
  report::write_file_atomically(dir / "fig7_1.csv", table.to_string());
  add_file(report, dir / "fig7_1.csv");
  for (const char* variant : {"quoted", "gamma_dyn"}) {
    report::GnuplotFigure figure;
    figure.title = std::string("Flight times against the reference, Wiper on B~ (") + variant + " amplitude)";
    figure.x_label = "impact k";
    figure.y_label = "flight time [s]";
    const std::string filter = "(strcol(1) eq '" + std::string(variant) + "'";
    figure.plot_command = "plot 'fig7_1.csv' skip 1 using 2:" + filter +
                          " ? $6 : 1/0) with points pt 6 ps 1.2 lc rgb '#888888' title 'reference', "
                          "'fig7_1.csv' skip 1 using 2:" + filter +
                          " ? $5 : 1/0) with points pt 2 lc rgb 'black' title 'measured'";
    draw(request, figure, dir, std::string("fig7_1_") + variant, report);
  }
  return report;
}

}  // namespace

void register_control_figure(CLI::App& control, std::function<int()>& action) {
  auto request = std::make_shared<FigureRequest>();
  auto json = std::make_shared<bool>(false);
  CLI::App* command = control.add_subcommand(
      "figure", "A closed-loop figure of the thesis (4.5, 7.1) as CSV, PNG and SVG");
  const std::map<std::string, ControlFigure> figures{{"4.5", ControlFigure::kFig45},
                                                     {"7.1", ControlFigure::kFig71}};
  command->add_option("figure", request->figure, "4.5: blind laws under noise; 7.1: Wiper's reference switches")
      ->required()
      ->transform(CLI::CheckedTransformer(figures));
  command->add_option("--out", request->out_dir, "output directory (default out/control-FIGURE)");
  command->add_option("--seeds", request->seeds, "noise seeds averaged per point (4.5)")->capture_default_str();
  command->add_flag("--no-plot", request->skip_plot, "write the CSV only");
  command->add_flag("--json", *json, "print machine-readable JSON instead of tables");
  command->callback([&action, request, json] {
    action = [request, json] {
      const bool first = request->figure == ControlFigure::kFig45;
      const std::filesystem::path dir =
          request->out_dir.empty() ? std::filesystem::path("out") / (first ? "control-fig4_5" : "control-fig7_1")
                                   : request->out_dir;
      report::ensure_directory(dir);
      const Json report = first ? figure_4_5(*request, dir) : figure_7_1(*request, dir);
      std::cout << (*json ? report.dump(2) + "\n" : render_text(report));
      return kExitOk;
    };
  });
}

}  // namespace wiper::cli

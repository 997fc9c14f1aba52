// `wiper analytic iterate`: a model iterated impact by impact from a perturbed
// fixed point, written to impacts.csv, with the observed convergence rate beside
// the spectral radius of the linearisation.

#include <filesystem>
#include <iostream>
#include <memory>
#include <variant>

#include "analytic/perturbed_iteration.h"
#include "cli/analysis_report.h"
#include "cli/analytic_commands.h"
#include "cli/exit_codes.h"
#include "cli/model_options.h"
#include "core/parameter_error.h"
#include "report/atomic_file.h"
#include "report/csv_table.h"
#include "report/gnuplot_figure.h"

namespace wiper::cli {

namespace {

using analytic::IterationOutcome;

// What the command asks of the library, and where it writes.
struct IterateRequest : analytic::IterationRequest {
  std::filesystem::path out_dir = "out/iterate";
  bool skip_plot = false;
};

// The impacts as impacts.csv: counts as integers, names as text, numbers in
// their shortest round-trip form.
std::string impacts_csv(const analytic::IterationTable& impacts) {
  report::CsvTable table(impacts.columns);
  for (const auto& cells : impacts.rows) {
    report::CsvTable::Row& row = table.add_row();
    for (const analytic::TableCell& cell : cells)
      std::visit([&row](const auto& value) { row.add(value); }, cell);
  }
  return table.to_string();
}

// The error against the return number on a log scale, beside the decay that
// the spectral radius predicts from the same start.
void draw_convergence(const IterationOutcome& outcome, const std::filesystem::path& dir,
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
      request->validate();
      report::ensure_directory(request->out_dir);
      const IterationOutcome outcome = analytic::perturbed_iteration(*request);
      const auto csv_path = request->out_dir / "impacts.csv";
      report::write_file_atomically(csv_path, impacts_csv(outcome.impacts));
      Json report = to_json(analytic::iteration_report(*request, outcome));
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

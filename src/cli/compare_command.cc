#include "cli/compare_command.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include "analysis/compare/compare.h"
#include "analysis/compare/compare_report.h"
#include "cli/exit_codes.h"
#include "cli/report_command.h"
#include "core/parameter_error.h"
#include "report/atomic_file.h"
#include "scenario/loader.h"
#include "scenario/writer.h"

namespace wiper::cli {

namespace {

struct CompareRequest {
  std::filesystem::path scenario_file;
  std::filesystem::path out_dir;
  std::vector<std::string> overrides;
  bool json = false;
  bool no_jacobian = false;
  bool no_figures = false;
  bool no_report = false;
  double perturbation = 1e-4;
};

int run_compare_command(const CompareRequest& request) {
  require_in_range("--perturbation", request.perturbation, 0.0, 0.1, Bound::kOpen, Bound::kClosed);
  scenario::LoadOptions options;
  options.overrides = request.overrides;
  options.check_runnable = true;
  const scenario::Scenario s = scenario::load_scenario(request.scenario_file, options);
  const compare::CompareSetup setup = compare::compare_setup(s);
  const std::filesystem::path dir =
      !request.out_dir.empty() ? request.out_dir
                               : std::filesystem::path(!s.output.directory.empty() ? s.output.directory
                                                                                   : "out/" + s.name)
                                         .concat("-compare");
  report::ensure_directory(dir);
  report::write_file_atomically(dir / "scenario.yaml", scenario::to_yaml(s));
  compare::CompareOptions compare_options;
  compare_options.jacobian = !request.no_jacobian;
  compare_options.fit.relative_step = request.perturbation;
  const compare::CompareResult result = compare::run_compare(setup, compare_options);
  compare::write_compare_directory(result, dir, !request.no_figures);
  const std::string report_line = request.no_report ? std::string() : write_directory_report(dir);
  if (request.json) {
    std::cout << compare::compare_json(result).dump(2) << "\n";
  } else {
    std::cout << compare::compare_table(result) << "wrote " << dir.string() << "\n" << report_line;
  }
  if (closed_loop::is_fault(result.loop.outcome)) return kExitFailure;
  return kExitOk;  // a lost puck still compares the impacts it made
}

}  // namespace

void register_compare_command(CLI::App& parent, std::function<int()>& action) {
  auto request = std::make_shared<CompareRequest>();
  CLI::App* command = parent.add_subcommand(
      "compare", "The physics plant against the exact planar model and the map B~, impact by impact");
  command->add_option("scenario", request->scenario_file, "a scenario file with plant.backend: physics")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--out", request->out_dir,
                      "the output directory (default: the scenario's output.directory + \"-compare\")");
  command->add_option("--set", request->overrides, "override a key: --set controller.parameters.amplitude_deg=3");
  command->add_option("--perturbation", request->perturbation,
                      "relative size of the Jacobian's perturbations (default 1e-4)");
  command->add_flag("--no-jacobian", request->no_jacobian, "skip the return map's Jacobian");
  command->add_flag("--no-figures", request->no_figures, "write the data files only");
  command->add_flag("--no-report", request->no_report, "do not write DIR/report.html (docs/report.md)");
  command->add_flag("--json", request->json, "print compare.json instead of the table");
  command->callback([&action, request] { action = [request] { return run_compare_command(*request); }; });
}

}  // namespace wiper::cli

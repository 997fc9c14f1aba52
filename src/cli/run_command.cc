#include "cli/run_command.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/analysis_report.h"
#include "cli/exit_codes.h"
#include "core/parameter_error.h"
#include "report/atomic_file.h"
#include "report/progress_bar.h"
#include "runner/run_directory.h"
#include "runner/scenario_run.h"
#include "scenario/loader.h"

namespace wiper::cli {

namespace {

struct RunRequest {
  std::filesystem::path scenario_file;
  std::filesystem::path out_dir;
  std::vector<std::string> overrides;
  bool json = false;
};

int run_scenario(const RunRequest& request) {
  scenario::LoadOptions options;
  options.overrides = request.overrides;
  options.check_runnable = true;
  const scenario::Scenario s = scenario::load_scenario(request.scenario_file, options);
  const std::filesystem::path dir = !request.out_dir.empty() ? request.out_dir
                                    : !s.output.directory.empty() ? std::filesystem::path(s.output.directory)
                                                                  : std::filesystem::path("out") / s.name;
  // The directory is made before the run: an unwritable one is refused before
  // any time is spent.
  report::ensure_directory(dir);
  report::ProgressBar bar("run " + s.name);
  runner::ScenarioRunOptions run_options;
  run_options.progress = [&bar](double fraction) { bar.update(fraction); };
  const runner::ScenarioRun run = runner::run_scenario(s, run_options);
  bar.finish();
  runner::write_run_directory(run, dir);
  const Json summary = runner::summary_json(run);
  std::string line = "run ";
  line.append(s.name).append(": ").append(run.verdict);
  if (!run.result.reason.empty()) line.append(" (").append(run.result.reason).append(")");
  line.append(", ").append(std::to_string(run.result.true_impacts.size())).append(" impacts; wrote ")
      .append(dir.string()).append("\n");
  std::cout << (request.json ? summary.dump(2) + "\n" : line);
  if (run.result.outcome == run::RunOutcome::kLost) return kExitPuckLost;
  if (run.result.outcome == run::RunOutcome::kControllerFault) return kExitFailure;
  return kExitOk;
}

}  // namespace

void register_run_command(CLI::App& parent, std::function<int()>& action) {
  auto request = std::make_shared<RunRequest>();
  CLI::App* command = parent.add_subcommand("run", "Run a scenario file: the main job");
  command->add_option("scenario", request->scenario_file, "a scenario file (docs/scenarios.md)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--out", request->out_dir, "the run directory (default: the scenario's output.directory)");
  command->add_option("--set", request->overrides, "override a key: --set controller.parameters.kappa_fb=0.3");
  command->add_flag("--json", request->json, "print the summary as JSON");
  command->callback([&action, request] { action = [request] { return run_scenario(*request); }; });
}

}  // namespace wiper::cli

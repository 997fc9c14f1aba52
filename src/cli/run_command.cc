#include "cli/run_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/analysis_report.h"
#include "cli/exit_codes.h"
#include "cli/report_command.h"
#include "core/parameter_error.h"
#include "render/render_run.h"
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
  std::filesystem::path video;  // --video FILE
  bool json = false;
  bool no_report = false;
};

bool writes(const scenario::Scenario& s, scenario::OutputItem item) {
  return std::find(s.output.write.begin(), s.output.write.end(), item) != s.output.write.end();
}

int run_scenario(const RunRequest& request) {
  scenario::LoadOptions options;
  options.overrides = request.overrides;
  options.check_runnable = true;
  scenario::Scenario s = scenario::load_scenario(request.scenario_file, options);
  // A video is drawn from the recording, never from the plant: ask for it.
  const bool video = !request.video.empty() || writes(s, scenario::OutputItem::kVideo);
  if (video && !writes(s, scenario::OutputItem::kTrajectory)) s.output.write.push_back(scenario::OutputItem::kTrajectory);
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
  const std::filesystem::path video_file = !video ? std::filesystem::path()
                                           : !request.video.empty() ? request.video
                                                                    : dir / "video.mp4";
  if (video) {
    render::RenderOptions render_options;
    render_options.video = video_file;
    render_options.progress = report::ProgressBar::stderr_is_terminal();
    render::render_run_directory(dir, render_options);
  }
  // The page reads the files just written, the video included.
  const std::string report_line =
      request.no_report ? std::string() : write_directory_report(dir, video_file);
  const Json summary = runner::summary_json(run);
  std::string line = "run ";
  line.append(s.name).append(": ").append(run.verdict);
  if (!run.result.reason.empty()) line.append(" (").append(run.result.reason).append(")");
  line.append(", ").append(std::to_string(run.result.true_impacts.size())).append(" impacts; wrote ")
      .append(dir.string()).append("\n");
  std::cout << (request.json ? summary.dump(2) + "\n" : line + report_line);
  if (run.result.outcome == closed_loop::RunOutcome::kLost) return kExitPuckLost;
  if (closed_loop::is_fault(run.result.outcome)) return kExitFailure;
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
  command->add_option("--video", request->video,
                      "also render the run to this H.264 MP4 (docs/rendering.md; output.write: [video] writes DIR/video.mp4)");
  command->add_flag("--json", request->json, "print the summary as JSON");
  command->add_flag("--no-report", request->no_report, "do not write DIR/report.html (docs/report.md)");
  command->callback([&action, request] { action = [request] { return run_scenario(*request); }; });
}

}  // namespace wiper::cli

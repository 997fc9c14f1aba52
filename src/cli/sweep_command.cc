#include "cli/sweep_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include <nlohmann/json.hpp>

#include "analysis/sweep/cell_plan.h"
#include "analysis/sweep/refined_sweep.h"
#include "analysis/sweep/refinement.h"
#include "analysis/sweep/shard.h"
#include "analysis/sweep/sweep_merge.h"
#include "analysis/sweep/sweep_run.h"
#include "analysis/sweep/sweep_spec.h"
#include "cli/exit_codes.h"
#include "cli/report_command.h"
#include "core/parameter_error.h"
#include "report/progress_bar.h"
#include "report/text_table.h"
#include "scenario/writer.h"

namespace wiper::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct SweepRequest {
  fs::path sweep_file;
  fs::path out_dir;
  int jobs = 0;  // 0: one per core
  std::string shard = "1/1";
  std::vector<fs::path> from;  // merge: further cell directories
  int show_cell = -1;
  bool skip_plot = false;
  bool no_report = false;
  bool json = false;
  int refine = -1;  // LEVELS of an adaptive sweep (refinement.h); -1: a plain sweep
  std::string analytic_model;  // map | planar: overrides the file's map.model; empty keeps it
};

// The sweep file, with --analytic-model (whose verdict the map scores against) applied.
sweep::SweepSpec load(const SweepRequest& request) {
  sweep::SweepSpec spec = sweep::load_sweep(request.sweep_file);
  if (request.analytic_model == "planar") spec.map.model = sweep::AnalyticModel::kPlanar;
  if (request.analytic_model == "map") spec.map.model = sweep::AnalyticModel::kMap;
  return spec;
}

fs::path output_directory(const SweepRequest& request, const sweep::SweepSpec& spec) {
  return request.out_dir.empty() ? fs::path(spec.output_directory) : request.out_dir;
}

std::string merge_text(const sweep::MergeReport& merged, const fs::path& dir) {
  std::string text = "merged ";
  text.append(std::to_string(merged.finished)).append(" of ").append(std::to_string(merged.cells));
  text.append(" cells into ").append((dir / "sweep.csv").string()).append("\n");
  if (merged.summary.contains("map") && merged.summary["map"].contains("agreement")) {
    const json& a = merged.summary["map"]["agreement"];
    text.append("agreement with the analytic region: ").append(std::to_string(a["agree"].get<int>()));
    text.append(" of ").append(std::to_string(a["compared"].get<int>())).append(" cells (");
    text.append(report::fixed_digits(100.0 * a["fraction"].get<double>(), 3)).append(" %)\n");
    for (const auto& [kind, count] : a["disagreements_by_kind"].items())
      text.append("  ").append(std::to_string(count.get<int>())).append(" ").append(kind).append("\n");
  }
  if (!merged.missing.empty()) {
    text.append("missing ").append(std::to_string(merged.missing.size())).append(" cells, the first ");
    text.append(std::to_string(merged.missing.front())).append(": run the sweep (or its shards) again\n");
  }
  return text;
}

std::string refinement_text(const json& refinement) {
  std::string text = "refined ";
  text.append(std::to_string(refinement["levels"].get<int>())).append(" levels: ");
  text.append(std::to_string(refinement["cells"].get<int>())).append(" of the fine grid's ");
  text.append(std::to_string(refinement["fine_grid_cells"].get<int>())).append(" cells (");
  text.append(report::fixed_digits(100.0 * refinement["fraction_of_fine_grid"].get<double>(), 3)).append(" %), per level");
  for (const json& count : refinement["cells_per_level"]) text.append(" ").append(std::to_string(count.get<int>()));
  text.append("; ").append(std::to_string(refinement["boundary_squares"].get<int>())).append(" boundary squares\n");
  return text;
}

int merge(const SweepRequest& request) {
  const sweep::SweepSpec spec = load(request);
  const fs::path dir = output_directory(request, spec);
  if (request.refine >= 0) {
    const sweep::RefinedGrid grid = sweep::refined_grid(spec, request.refine);
    const sweep::MergeReport merged = sweep::merge_refined_sweep(grid, request.from, dir, !request.skip_plot);
    std::cout << (request.json ? merged.summary.dump(2) + "\n"
                               : merge_text(merged, dir) + refinement_text(merged.summary["refinement"]));
    return merged.missing.empty() && merged.summary["refinement"]["complete"].get<bool>() ? kExitOk : kExitFailure;
  }
  const auto plan = sweep::plan_cells(spec);
  const sweep::MergeReport merged = sweep::merge_sweep(spec, plan, request.from, dir, !request.skip_plot);
  const std::string report_line = request.no_report ? std::string() : write_directory_report(dir);
  std::cout << (request.json ? merged.summary.dump(2) + "\n" : merge_text(merged, dir) + report_line);
  return merged.missing.empty() ? kExitOk : kExitFailure;
}

int show(const SweepRequest& request, const std::vector<sweep::PlannedCell>& plan) {
  if (request.show_cell >= static_cast<int>(plan.size()))
    throw ParameterError("--cell", std::to_string(request.show_cell),
                         "[0, " + std::to_string(plan.size() - 1) + "]");
  const sweep::PlannedCell& cell = plan[static_cast<std::size_t>(request.show_cell)];
  std::cout << "# cell " << cell.index << " (hash " << cell.hash << ")"
            << (cell.refusal.empty() ? "" : "; refused: " + cell.refusal) << "\n"
            << scenario::to_yaml(cell.scenario);
  return kExitOk;
}

std::string run_text(const std::string& name, const sweep::SweepRunStats& stats, const sweep::Shard& shard, int jobs) {
  std::string text = "sweep " + name + ": ";
  text.append(std::to_string(stats.cells)).append(" cells");
  if (!shard.whole()) text.append(", shard ").append(shard.text()).append(" has ").append(std::to_string(stats.in_shard));
  text.append("; ").append(std::to_string(stats.already_done)).append(" already finished, ran ");
  text.append(std::to_string(stats.ran)).append(" in ").append(report::fixed_digits(stats.wall_s, 3)).append(" s (");
  text.append(report::fixed_digits(stats.cells_per_s(), 3)).append(" cells/s, ").append(std::to_string(jobs));
  text.append(jobs == 1 ? " job)\n" : " jobs)\n");
  if (stats.crashed) text.append(std::to_string(stats.crashed)).append(" cells crashed (recorded as crashed)\n");
  if (stats.unfinished) text.append(std::to_string(stats.unfinished)).append(" cells did not finish: run again\n");
  return text;
}

json run_json(const std::string& name, const sweep::SweepRunStats& stats, const sweep::Shard& shard, int jobs) {
  return {{"sweep", name},        {"cells", stats.cells},
          {"shard", shard.text()},     {"in_shard", stats.in_shard},
          {"already_done", stats.already_done}, {"ran", stats.ran},
          {"crashed", stats.crashed},  {"unfinished", stats.unfinished},
          {"jobs", jobs},              {"wall_s", stats.wall_s},
          {"cells_per_s", stats.cells_per_s()}};
}

// An adaptive sweep: the levels as far as the records allow, merged once every
// level is complete (and the sweep is not one shard of several).
int refined_run(const SweepRequest& request, const sweep::SweepSpec& spec, const sweep::Shard& shard,
                sweep::SweepRunOptions options) {
  const sweep::RefinedGrid grid = sweep::refined_grid(spec, request.refine);
  if (request.show_cell >= 0) {
    if (request.show_cell >= grid.fine_cells())
      throw ParameterError("--cell", std::to_string(request.show_cell), "[0, " + std::to_string(grid.fine_cells() - 1) + "]");
    SweepRequest first = request;
    first.show_cell = 0;  // the first (only) cell of the plan below
    return show(first, sweep::plan_cells(grid.fine, {request.show_cell}));
  }
  const sweep::RefinedRunStats stats = sweep::run_refined_sweep(grid, options);
  const sweep::RefinedPlan& plan = stats.plan;
  json report = run_json(spec.name, stats.totals, shard, options.jobs);
  std::string text = run_text(spec.name, stats.totals, shard, options.jobs);
  report["refinement"] = {{"levels", grid.levels}, {"levels_walked", plan.levels_planned},
                          {"cells_per_level", plan.cells_per_level}, {"complete", plan.complete()}};
  int code = plan.complete() ? kExitOk : kExitFailure;
  if (!plan.complete()) {
    text.append("level ").append(std::to_string(plan.levels_planned - 1)).append(" of ");
    text.append(std::to_string(grid.levels)).append(": ").append(std::to_string(plan.missing.size()));
    text.append(" cells without a record (other shards', or unfinished): run again when they are done\n");
  } else if (shard.whole()) {
    const sweep::MergeReport merged = sweep::merge_refined_sweep(grid, {}, options.out_dir, !request.skip_plot);
    report["merge"] = merged.summary;
    text.append(merge_text(merged, options.out_dir)).append(refinement_text(merged.summary["refinement"]));
    if (!merged.missing.empty()) code = kExitFailure;
  } else {
    text.append("merge the shards with: wiper sweep merge ").append(request.sweep_file.string());
    text.append(" --refine ").append(std::to_string(grid.levels));
    text.append(" --out ").append(options.out_dir.string()).append("\n");
  }
  std::cout << (request.json ? report.dump(2) + "\n" : text);
  return code;
}

int sweep_run(const SweepRequest& request) {
  const sweep::SweepSpec spec = load(request);
  const sweep::Shard shard = sweep::parse_shard(request.shard);
  const int jobs = request.jobs > 0 ? request.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  sweep::SweepRunOptions options;
  options.out_dir = output_directory(request, spec);
  options.jobs = jobs;
  options.shard = shard;
  options.progress_bar = report::ProgressBar::stderr_is_terminal();
  if (request.refine >= 0) return refined_run(request, spec, shard, options);
  const auto plan = sweep::plan_cells(spec);
  if (request.show_cell >= 0) return show(request, plan);
  const sweep::SweepRunStats stats = sweep::run_sweep(plan, options);
  json report = run_json(spec.name, stats, shard, jobs);
  std::string text = run_text(spec.name, stats, shard, jobs);
  int code = stats.unfinished ? kExitFailure : kExitOk;
  if (shard.whole()) {
    const sweep::MergeReport merged = sweep::merge_sweep(spec, plan, {}, options.out_dir, !request.skip_plot);
    report["merge"] = merged.summary;
    text.append(merge_text(merged, options.out_dir));
    if (!request.no_report) text.append(write_directory_report(options.out_dir));
    if (!merged.missing.empty()) code = kExitFailure;
  } else {
    text.append("merge the shards with: wiper sweep merge ").append(request.sweep_file.string());
    text.append(" --out ").append(options.out_dir.string()).append("\n");
  }
  std::cout << (request.json ? report.dump(2) + "\n" : text);
  return code;
}

}  // namespace

void register_sweep_command(CLI::App& parent, std::function<int()>& action) {
  auto request = std::make_shared<SweepRequest>();
  CLI::App* command = parent.add_subcommand(
      "sweep", "Run a grid or list of scenario variants (a sweep file) into a stability map");
  command->add_option("sweep", request->sweep_file, "a sweep file (docs/sweeps.md)")->check(CLI::ExistingFile);
  command->add_option("--out", request->out_dir, "the sweep's directory (default: the file's output.directory)");
  command->add_option("--jobs,-j", request->jobs, "processes at once (default: one per core)")
      ->check(CLI::Range(1, 1024));
  command->add_option("--shard", request->shard, "run only shard I of N (1-based): cells with index % N == I - 1");
  command->add_option("--cell", request->show_cell, "print cell I's resolved scenario instead of running")
      ->check(CLI::NonNegativeNumber);
  command->add_flag("--no-plot", request->skip_plot, "write the CSV and JSON only");
  command->add_flag("--no-report", request->no_report, "do not write DIR/report.html (docs/report.md)");
  command->add_flag("--json", request->json, "print machine-readable JSON");
  command->add_option("--refine", request->refine,
                      "adaptive: halve the map's grid LEVELS times where neighbouring cells disagree")
      ->check(CLI::Range(0, sweep::kMaxRefineLevels));
  command->add_option("--analytic-model", request->analytic_model,
                      "score the map against B~ (map) or the exact planar model (planar); default: map.model")
      ->check(CLI::IsMember({"map", "planar"}));

  auto merge_request = std::make_shared<SweepRequest>();
  CLI::App* merge_command = command->add_subcommand("merge", "Merge the finished cells of a (sharded) sweep");
  merge_command->add_option("sweep", merge_request->sweep_file, "the sweep file")->required()->check(CLI::ExistingFile);
  merge_command->add_option("--out", merge_request->out_dir, "the sweep's directory (default: output.directory)");
  merge_command->add_option("--from", merge_request->from, "further directories holding cells/ (shards run elsewhere)")
      ->check(CLI::ExistingDirectory);
  merge_command->add_flag("--no-plot", merge_request->skip_plot, "write the CSV and JSON only");
  merge_command->add_flag("--no-report", merge_request->no_report, "do not write DIR/report.html (docs/report.md)");
  merge_command->add_flag("--json", merge_request->json, "print machine-readable JSON");
  merge_command->add_option("--refine", merge_request->refine, "merge an adaptive sweep of LEVELS levels")
      ->check(CLI::Range(0, sweep::kMaxRefineLevels));
  merge_command->add_option("--analytic-model", merge_request->analytic_model,
                            "score the map against B~ (map) or the exact planar model (planar); default: map.model")
      ->check(CLI::IsMember({"map", "planar"}));
  merge_command->callback([&action, merge_request] { action = [merge_request] { return merge(*merge_request); }; });

  command->callback([&action, request, command] {
    if (command->got_subcommand("merge")) return;
    if (request->sweep_file.empty()) throw CLI::RequiredError("sweep");
    action = [request] { return sweep_run(*request); };
  });
}

}  // namespace wiper::cli

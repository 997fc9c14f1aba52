#include "analysis/sweep/refined_sweep.h"

#include "analysis/sweep/cell_store.h"
#include "analysis/sweep/refined_map.h"
#include "report/atomic_file.h"

namespace wiper::sweep {

namespace fs = std::filesystem;

RefinedRunStats run_refined_sweep(const RefinedGrid& grid, const SweepRunOptions& options) {
  RefinedRunStats stats;
  SweepRunStats& t = stats.totals;
  // A level's cells are dealt to the shards round-robin by their rank in the
  // level, not by fine index: the coarse cells' fine indices are all multiples
  // of 2^LEVELS, and would fall to one shard.
  SweepRunOptions whole = options;
  whole.shard = Shard{};
  const auto run = [&](int, const std::vector<PlannedCell>& cells) {
    std::vector<PlannedCell> share;
    for (std::size_t rank = 0; rank < cells.size(); ++rank)
      if (options.shard.contains(static_cast<int>(rank))) share.push_back(cells[rank]);
    const SweepRunStats level = run_sweep(share, whole);
    t.in_shard += level.in_shard;
    t.already_done += level.already_done;
    t.ran += level.ran;
    t.crashed += level.crashed;
    t.unfinished += level.unfinished;
    t.wall_s += level.wall_s;
  };
  const auto lookup = [&](const PlannedCell& cell) { return finished_cell(options.out_dir, cell); };
  stats.plan = walk_refinement(grid, lookup, run);
  t.cells = static_cast<int>(stats.plan.cells.size());
  return stats;
}

MergeReport merge_refined_sweep(const RefinedGrid& grid, const std::vector<fs::path>& from, const fs::path& out_dir,
                                bool draw) {
  std::vector<fs::path> directories = {out_dir};
  directories.insert(directories.end(), from.begin(), from.end());
  const auto lookup = [&](const PlannedCell& cell) {
    std::optional<CellResult> record;
    for (const fs::path& directory : directories)
      if ((record = finished_cell(directory, cell))) break;
    return record;
  };
  const RefinedPlan plan = walk_refinement(grid, lookup, {});
  MergeReport report = merge_sweep(grid.fine, plan.planned(), from, out_dir, draw);
  const std::vector<Square> boundary = mixed_squares(plan);
  const auto files = write_refined_map(grid, plan, boundary, out_dir, draw);
  report.files.insert(report.files.end(), files.begin(), files.end());
  int levels_cells = 0;
  for (int count : plan.cells_per_level) levels_cells += count;
  report.summary["refinement"] = {{"levels", grid.levels},
                                  {"levels_walked", plan.levels_planned},
                                  {"complete", plan.complete()},
                                  {"cells_per_level", plan.cells_per_level},
                                  {"cells", levels_cells},
                                  {"fine_grid", {grid.fine_nx, grid.fine_ny}},
                                  {"fine_grid_cells", grid.fine_cells()},
                                  {"fraction_of_fine_grid", static_cast<double>(levels_cells) / grid.fine_cells()},
                                  {"boundary_squares", boundary.size()}};
  report::write_file_atomically(out_dir / "sweep.json", report.summary.dump(2) + "\n");
  return report;
}

}  // namespace wiper::sweep

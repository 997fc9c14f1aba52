#pragma once
// Running and merging an adaptive sweep (refinement.h): the levels one after
// the other, each a plain sweep of its new cells (sweep_run.h) into the same
// cells/ directory, under their fine-grid indices. Shard I of N runs the
// cells of rank I - 1 modulo N in each level (by fine index). A shard stops at the first
// level whose earlier cells other shards have not finished yet: run it again
// once they have (docs/sweeps.md); every invocation resumes where the records
// end, so a killed refinement loses only the cells in flight.

#include <filesystem>
#include <vector>

#include "analysis/sweep/refinement.h"
#include "analysis/sweep/sweep_merge.h"
#include "analysis/sweep/sweep_run.h"

namespace wiper::sweep {

struct RefinedRunStats {
  SweepRunStats totals;  // over the levels run (cells: of every level planned)
  RefinedPlan plan;
};

RefinedRunStats run_refined_sweep(const RefinedGrid& grid, const SweepRunOptions& options);

// merge_sweep (sweep_merge.h) of the cells walked, plus refinement.csv (each
// cell's level and the box it stands for), boundary.csv (the mixed squares of
// the finest level: the boundary), sweep.json's "refinement" and (draw) the
// refined map (refined_map.{gp,png,svg}).
MergeReport merge_refined_sweep(const RefinedGrid& grid, const std::vector<std::filesystem::path>& from,
                                const std::filesystem::path& out_dir, bool draw);

}  // namespace wiper::sweep

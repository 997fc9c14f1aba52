#pragma once
// Merging a sweep: every planned cell's record, from the sweep's own cells/
// and any further directories (shards run elsewhere), sorted by cell index
// into sweep.csv, with sweep.json (counts) and, when the sweep names its map
// axes, the stability map (stability_map.h). The result depends only on the
// records, never on how many processes or shards made them.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/sweep/cell_plan.h"
#include "analysis/sweep/cell_result.h"

namespace wiper::sweep {

struct CollectedCells {
  std::vector<CellResult> cells;  // by index
  std::vector<int> missing;       // planned cells without a current record
};

// A record counts when its hash is the planned cell's; the first directory
// holding one wins (all hold the same bytes for the same hash).
CollectedCells collect_cells(const std::vector<PlannedCell>& plan,
                             const std::vector<std::filesystem::path>& directories);

std::string sweep_csv(const SweepSpec& spec, const std::vector<PlannedCell>& plan,
                      const std::vector<CellResult>& cells);

struct MergeReport {
  int cells = 0, finished = 0;
  std::vector<int> missing;
  nlohmann::json summary;          // what sweep.json holds
  std::vector<std::string> files;  // written, relative to the output directory
};

// Writes sweep.csv, sweep.json and the map into `out_dir`. Throws
// report::OutputError when a file cannot be written (or gnuplot fails).
MergeReport merge_sweep(const SweepSpec& spec, const std::vector<PlannedCell>& plan,
                        const std::vector<std::filesystem::path>& from, const std::filesystem::path& out_dir,
                        bool draw);

}  // namespace wiper::sweep

#pragma once
// Runs the cells of one shard of a sweep that are not finished yet, each in
// its own process (process_pool.h), `jobs` at once, each written to
// cells/<index>.json as it finishes (cell_store.h). Restarting skips the
// finished cells; a killed sweep loses only those in flight. Which process
// ran a cell, and when, changes nothing in its record.

#include <filesystem>
#include <functional>
#include <vector>

#include "analysis/sweep/cell_plan.h"
#include "analysis/sweep/cell_result.h"
#include "analysis/sweep/shard.h"

namespace wiper::sweep {

using CellRunner = std::function<CellResult(const PlannedCell&)>;

struct SweepRunOptions {
  std::filesystem::path out_dir;
  int jobs = 1;
  Shard shard;
  bool progress_bar = false;  // draw on stderr (the CLI passes isatty)
  // Address-space cap of each cell's process: a run whose memory runs away
  // (impacts chattering faster than the loop can stop them) fails with
  // std::bad_alloc at the same point every time instead of exhausting the
  // machine. 0: no cap.
  long long cell_memory_limit_bytes = 4LL << 30;
  CellRunner runner = run_cell;
};

struct SweepRunStats {
  int cells = 0;        // in the sweep
  int in_shard = 0;     // of them in this shard
  int already_done = 0; // finished before this invocation
  int ran = 0;          // finished now
  int crashed = 0;      // died on a crash signal, recorded as crashed
  int unfinished = 0;   // failed to write or were killed: run again next time
  double wall_s = 0;    // of this invocation's runs
  double cells_per_s() const { return wall_s > 0 ? ran / wall_s : 0; }
};

// Throws report::OutputError when the cells directory cannot be created.
SweepRunStats run_sweep(const std::vector<PlannedCell>& cells, const SweepRunOptions& options);

}  // namespace wiper::sweep

#include "analysis/sweep/sweep_run.h"

#include <sys/resource.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>

#include "analysis/sweep/cell_store.h"
#include "analysis/sweep/process_pool.h"
#include "report/atomic_file.h"
#include "report/progress_bar.h"

namespace wiper::sweep {

namespace {
constexpr int kOutputFailed = 3;

std::string progress_detail(int done, int total, double elapsed_s) {
  std::string detail = std::to_string(done);
  detail.append("/").append(std::to_string(total)).append(" cells");
  if (done > 0 && elapsed_s > 0) {
    char rate[32];
    std::snprintf(rate, sizeof rate, ", %.2f cells/s", done / elapsed_s);
    detail.append(rate);
  }
  return detail;
}
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif

SweepRunStats run_sweep(const std::vector<PlannedCell>& cells, const SweepRunOptions& options) {
  SweepRunStats stats;
  stats.cells = static_cast<int>(cells.size());
  report::ensure_directory(cells_directory(options.out_dir));
  // Positions in `cells`, which may hold only some of a sweep's cells (an
  // adaptive sweep's level: refinement.h).
  std::vector<int> todo;
  for (std::size_t position = 0; position < cells.size(); ++position) {
    const PlannedCell& cell = cells[position];
    if (!options.shard.contains(cell.index)) continue;
    ++stats.in_shard;
    if (finished_cell(options.out_dir, cell)) ++stats.already_done;
    else todo.push_back(static_cast<int>(position));
  }
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  report::ProgressBar bar("sweep", options.progress_bar && !todo.empty());
  const int total = static_cast<int>(todo.size());
  bar.update(0.0, progress_detail(0, total, 0));
  const auto work = [&](int position) {
    // AddressSanitizer reserves terabytes of address space for its shadow
    // memory: under it, an address-space cap would fail every cell.
    if (options.cell_memory_limit_bytes > 0 && !kAddressSanitizer) {
      const rlimit cap{static_cast<rlim_t>(options.cell_memory_limit_bytes),
                       static_cast<rlim_t>(options.cell_memory_limit_bytes)};
      ::setrlimit(RLIMIT_AS, &cap);
    }
    const CellResult result = options.runner(cells[static_cast<std::size_t>(position)]);
    try {
      write_cell(options.out_dir, result);
    } catch (const report::OutputError& e) {
      std::fprintf(stderr, "wiper: error: %s\n", e.what());
      return kOutputFailed;
    }
    return 0;
  };
  int done = 0;
  const auto finished = [&](int position, const ChildExit& exit) {
    const PlannedCell& cell = cells[static_cast<std::size_t>(position)];
    if (!exit.signalled && exit.code == 0) {
      ++stats.ran;
    } else if (exit.signalled && is_crash_signal(exit.signal)) {
      // A run that crashes crashes again: record it, or the sweep never completes.
      std::string reason = "signal ";
      reason.append(std::to_string(exit.signal)).append(" (").append(strsignal(exit.signal)).append(")");
      write_cell(options.out_dir, unrun_cell(cell, "crashed", reason));
      ++stats.crashed;
    } else {
      ++stats.unfinished;
    }
    ++done;
    bar.update(static_cast<double>(done) / total, progress_detail(done, total, elapsed()));
  };
  run_in_children(todo, options.jobs, work, finished);
  bar.finish();
  stats.wall_s = elapsed();
  return stats;
}

}  // namespace wiper::sweep

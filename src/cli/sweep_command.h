#pragma once
// `wiper sweep SWEEP.yaml [--out DIR] [--jobs N] [--shard I/N]`: every cell of
// a sweep file (docs/sweeps.md) run as a scenario, in parallel processes, each
// written to DIR/cells/<index>.json as it finishes; a restarted sweep skips
// the finished cells. Unsharded, the cells are then merged into sweep.csv,
// sweep.json and the stability map. `wiper sweep merge SWEEP.yaml [--out DIR]
// [--from DIR]...` merges the cells of sharded runs.

#include <CLI/CLI.hpp>
#include <functional>

namespace wiper::cli {

void register_sweep_command(CLI::App& parent, std::function<int()>& action);

}  // namespace wiper::cli

#pragma once
// `wiper run SCENARIO [--out DIR] [--set key=value]...`: the main job. Loads
// and validates the scenario (nothing runs if it is refused), builds the plant,
// the impact sensor and the controller, runs the closed loop, and writes into
// the run directory: scenario.yaml (the fully resolved scenario that ran),
// impacts.csv (true and measured impacts), summary.json, and the flight-time
// plot. A lost puck ends with exit code 3, everything written so far kept.

#include <CLI/CLI.hpp>
#include <functional>

namespace wiper::cli {

void register_run_command(CLI::App& parent, std::function<int()>& action);

}  // namespace wiper::cli

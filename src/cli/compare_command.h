#pragma once
// `wiper compare SCENARIO [--out DIR] [--set key=value]...`: the physics plant
// against the analytic maps, impact by impact (docs/compare.md). Runs the
// scenario (physics backend) with every command logged; from each physics
// impact predicts the next with the exact planar model and the map B~ (6.60);
// compares the steady state with the orbit's fixed point; estimates the return
// map's Jacobian from the physics by least squares and prints its eigenvalues
// beside the analytic ones. Writes compare.json, compare.csv, eigenvalues.csv
// and the figures into DIR (default: the scenario's output directory + "-compare").

#include <CLI/CLI.hpp>
#include <functional>

namespace wiper::cli {

void register_compare_command(CLI::App& parent, std::function<int()>& action);

}  // namespace wiper::cli

#pragma once
// `wiper analytic ...`: the thesis's analytic models from the command line.
//   fixed-point  an orbit's fixed point, eigenvalues and stability verdict
//   region       a stability figure (6.5a, 6.5b, 6.6, 6.8, ball) as CSV + PNG + SVG
//   iterate      the map iterated from a perturbed fixed point, impact by impact

#include <CLI/CLI.hpp>
#include <functional>

namespace wiper::cli {

// Registers the subcommands on `parent`. The subcommand that runs stores its
// action in `action`, called after parsing; it returns the exit code.
void register_analytic_command(CLI::App& parent, std::function<int()>& action);

}  // namespace wiper::cli

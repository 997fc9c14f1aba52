#pragma once
// Registration of each `wiper analytic` subcommand (one file each).

#include <CLI/CLI.hpp>
#include <functional>

namespace wiper::cli {

void register_fixed_point(CLI::App& analytic, std::function<int()>& action);
void register_region(CLI::App& analytic, std::function<int()>& action);
void register_iterate(CLI::App& analytic, std::function<int()>& action);

}  // namespace wiper::cli

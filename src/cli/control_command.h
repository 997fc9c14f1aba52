#pragma once
// `wiper control ...`: the controllers and their closed loops on the analytic plants.
//   list     the registered controllers, their plants and parameters
//   figure   a thesis figure of the closed loop (4.5, 7.1) as CSV and plots

#include <CLI/CLI.hpp>
#include <functional>

namespace wiper::cli {

void register_control_command(CLI::App& parent, std::function<int()>& action);

}  // namespace wiper::cli

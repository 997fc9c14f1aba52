#pragma once
// `wiper control figure NAME`: closed-loop figures of the thesis on the
// analytic plants, as CSV and gnuplot plots.

#include <CLI/CLI.hpp>
#include <functional>

namespace wiper::cli {

void register_control_figure(CLI::App& control, std::function<int()>& action);

}  // namespace wiper::cli

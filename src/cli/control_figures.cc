#include "cli/control_figures.h"

namespace wiper::cli {

// The figures are added once their computations land (src/run/figure_*.h).
void register_control_figure(CLI::App&, std::function<int()>&) {}

}  // namespace wiper::cli

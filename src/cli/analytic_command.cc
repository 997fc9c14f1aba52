#include "cli/analytic_command.h"

#include "cli/analytic_commands.h"

namespace wiper::cli {

void register_analytic_command(CLI::App& parent, std::function<int()>& action) {
  CLI::App* analytic = parent.add_subcommand(
      "analytic", "The thesis's analytic models: fixed points, stability, regions, iterations");
  analytic->require_subcommand(1);
  register_fixed_point(*analytic, action);
  register_region(*analytic, action);
  register_iterate(*analytic, action);
}

}  // namespace wiper::cli

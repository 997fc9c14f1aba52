// `wiper analytic fixed-point`: the fixed point of an orbit, its eigenvalues and
// the stability verdict.

#include <iostream>
#include <memory>

#include "analytic/fixed_point_report.h"
#include "cli/analysis_report.h"
#include "cli/analytic_commands.h"
#include "cli/exit_codes.h"
#include "cli/model_options.h"

namespace wiper::cli {

void register_fixed_point(CLI::App& analytic, std::function<int()>& action) {
  auto options = std::make_shared<ModelOptions>();
  auto json = std::make_shared<bool>(false);
  CLI::App* command = analytic.add_subcommand(
      "fixed-point", "An orbit's fixed point, its eigenvalues and the stability verdict");
  add_model_options(*command, *options);
  command->add_flag("--json", *json, "print machine-readable JSON instead of tables");
  command->callback([&action, options, json] {
    action = [options, json] {
      const Json report = to_json(analytic::fixed_point_report(*options));
      std::cout << (*json ? report.dump(2) + "\n" : render_text(report));
      return kExitOk;
    };
  });
}

}  // namespace wiper::cli

// The wiper program. Every subcommand parses its options, validates them
// (refusing bad input with exit code 2 before anything runs), then runs.

#include <CLI/CLI.hpp>
#include <functional>
#include <exception>
#include <iostream>

#include "cli/analytic_command.h"
#include "cli/compare_command.h"
#include "cli/control_command.h"
#include "cli/render_command.h"
#include "cli/report_command.h"
#include "cli/run_command.h"
#include "cli/sweep_command.h"
#include "cli/validate_command.h"
#include "cli/exit_codes.h"
#include "core/parameter_error.h"
#include "core/version.h"
#include "report/atomic_file.h"

int main(int argc, char** argv) {
  using namespace wiper::cli;
  CLI::App app{"wiper: simulator of the Wiper impact-juggling robot and its analytic models"};
  app.set_version_flag("--version", wiper::kVersion);
  app.set_config("--config", "", "read options from a TOML/INI file (see scenarios/)");
  app.require_subcommand(1);
  std::function<int()> action;
  register_analytic_command(app, action);
  register_control_command(app, action);
  register_validate_command(app, action);
  register_run_command(app, action);
  register_render_command(app, action);
  register_sweep_command(app, action);
  register_compare_command(app, action);
  register_report_command(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and the usage hint
    return kExitInvalidInput;
  }
  try {
    return action ? action() : kExitOk;
  } catch (const wiper::ParameterError& e) {
    std::cerr << "wiper: error: " << e.what() << "\n";
    return kExitInvalidInput;
  } catch (const wiper::report::OutputError& e) {
    std::cerr << "wiper: error: " << e.what() << "\n";
    return kExitFailure;
  } catch (const std::exception& e) {
    // Not the user's fault: an invariant of ours broke. Say so plainly.
    std::cerr << "wiper: internal error: " << e.what() << "\n";
    return kExitFailure;
  }
}

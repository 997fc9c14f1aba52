#include <CLI/CLI.hpp>

#include "core/version.h"

int main(int argc, char** argv) {
  CLI::App app{"wiper: simulator of the Wiper impact-juggling robot and its analytic models"};
  app.set_version_flag("--version", wiper::kVersion);
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}

#pragma once
// Command-line options shared by the analytic subcommands: the physical model
// and the orbit to analyse (analytic/model_parameters.h), bound to their flags.

#include <CLI/CLI.hpp>

#include "analytic/model_parameters.h"

namespace wiper::cli {

using analytic::is_ball;
using analytic::ModelKind;
using analytic::to_string;
using ModelOptions = analytic::ModelParameters;

void add_model_options(CLI::App& command, ModelOptions& options);

}  // namespace wiper::cli

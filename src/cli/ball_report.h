#pragma once
// The 1D bouncing ball in the analytic subcommands (--model ball | ball-map).

#include <filesystem>

#include "cli/analysis_report.h"
#include "cli/iterate_request.h"
#include "cli/model_options.h"
#include "cli/region_figures.h"

namespace wiper::cli {

Json ball_fixed_point(const ModelOptions& options);
IterateOutcome iterate_ball(const IterateRequest& request);

}  // namespace wiper::cli

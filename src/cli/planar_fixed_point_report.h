#pragma once
// `wiper analytic fixed-point --model planar`: the exact planar model's own
// periodic orbit (analytic/planar_orbit.h) beside B~'s, with its eigenvalues.

#include "cli/analysis_report.h"
#include "cli/model_options.h"

namespace wiper::cli {

Json planar_fixed_point_report(const ModelOptions& options);

}  // namespace wiper::cli

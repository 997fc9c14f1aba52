#pragma once
// The fully resolved scenario as YAML: every key explicit (defaults filled
// in, includes and --set overrides applied), loadable again to the same
// Scenario. A run directory keeps it, so that a run can be repeated exactly.

#include <string>

#include "scenario/scenario.h"

namespace wiper::scenario {

std::string to_yaml(const Scenario& scenario);

// The shortest decimal degrees that convert back (deg_to_rad) to exactly
// `radians`, so that writing and loading again changes no bit.
std::string degrees_text(double radians);

}  // namespace wiper::scenario

#pragma once
// The result of an analytic subcommand, built once as JSON and printed either as
// that JSON (--json, for programs) or as tables (for people).
//
// Layout: {"command": ..., "parameters": {name: value}, "quantities":
// [{"name", "value", "unit", "equation"}], "eigenvalues": [{"re", "im", "abs"}],
// "spectral_radius", "verdict", "files": [paths]}; every key but "command" is
// optional.

#include <complex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analytic/analytic_report.h"
#include "analytic/jacobian.h"

namespace wiper::cli {

using Json = nlohmann::ordered_json;

void add_quantity(Json& report, const std::string& name, double value, const std::string& unit,
                  const std::string& equation);
void add_spectrum(Json& report, const analytic::Spectrum& spectrum);
// The library's report in this layout (its fixed point and Jacobian are not printed).
Json to_json(const analytic::AnalyticReport& report);
std::string render_text(const Json& report);

}  // namespace wiper::cli

#include "analysis/sweep/cell_result.h"

#include <cmath>

#include "core/parameter_error.h"

namespace wiper::sweep {

using nlohmann::json;

namespace {

json number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }
double number_from(const json& value) { return value.is_null() ? NAN : value.get<double>(); }

json pair(const double (&values)[2]) { return json::array({number(values[0]), number(values[1])}); }
void pair_from(const json& value, double (&values)[2]) {
  values[0] = number_from(value.at(0));
  values[1] = number_from(value.at(1));
}

json key_values(const KeyValues& values) {
  json out = json::array();
  for (const auto& [key, text] : values) out.push_back(json::array({key, text}));
  return out;
}
KeyValues key_values_from(const json& value) {
  KeyValues out;
  for (const json& item : value) out.emplace_back(item.at(0).get<std::string>(), item.at(1).get<std::string>());
  return out;
}

json steady_json(const runner::SteadyState& s) {
  return {{"impacts", s.impacts},
          {"flight_mean_s", number(s.flight_mean_s)},
          {"flight_std_s", number(s.flight_std_s)},
          {"flight_after_mean_s", pair(s.flight_after_mean_s)},
          {"flight_after_std_s", pair(s.flight_after_std_s)},
          {"position_mean_m", pair(s.position_mean_m)},
          {"position_std_m", pair(s.position_std_m)},
          {"phase_mean_rad", pair(s.phase_mean_rad)},
          {"phase_std_rad", pair(s.phase_std_rad)},
          {"predicted_flight_s", number(s.predicted_flight_s)},
          {"predicted_flight_after_s", pair(s.predicted_flight_after_s)},
          {"predicted_position_m", pair(s.predicted_position_m)},
          {"predicted_phase_rad", pair(s.predicted_phase_rad)}};
}

runner::SteadyState steady_from(const json& j) {
  runner::SteadyState s;
  s.impacts = j.at("impacts").get<int>();
  s.flight_mean_s = number_from(j.at("flight_mean_s"));
  s.flight_std_s = number_from(j.at("flight_std_s"));
  pair_from(j.at("flight_after_mean_s"), s.flight_after_mean_s);
  pair_from(j.at("flight_after_std_s"), s.flight_after_std_s);
  pair_from(j.at("position_mean_m"), s.position_mean_m);
  pair_from(j.at("position_std_m"), s.position_std_m);
  pair_from(j.at("phase_mean_rad"), s.phase_mean_rad);
  pair_from(j.at("phase_std_rad"), s.phase_std_rad);
  s.predicted_flight_s = number_from(j.at("predicted_flight_s"));
  pair_from(j.at("predicted_flight_after_s"), s.predicted_flight_after_s);
  pair_from(j.at("predicted_position_m"), s.predicted_position_m);
  pair_from(j.at("predicted_phase_rad"), s.predicted_phase_rad);
  return s;
}

}  // namespace

CellResult cell_result(const PlannedCell& cell, const runner::ScenarioRun& run) {
  CellResult out;
  out.index = cell.index;
  out.hash = cell.hash;
  out.values = cell.values;
  out.derived = cell.derived;
  out.outcome = closed_loop::to_string(run.result.outcome);
  out.verdict = run.verdict;
  out.reason = run.result.reason;
  out.true_impacts = static_cast<long long>(run.result.true_impacts.size());
  out.measured_impacts = static_cast<long long>(run.result.measured_impacts.size());
  out.clamped_commands = run.result.clamped_commands;
  out.end_time_s = run.result.end_time_s;
  out.steady = run.steady;
  return out;
}

CellResult unrun_cell(const PlannedCell& cell, const std::string& outcome, const std::string& reason) {
  CellResult out;
  out.index = cell.index;
  out.hash = cell.hash;
  out.values = cell.values;
  out.derived = cell.derived;
  out.outcome = out.verdict = outcome;
  out.reason = reason;
  return out;
}

CellResult run_cell(const PlannedCell& cell) {
  if (!cell.refusal.empty()) return unrun_cell(cell, "refused", cell.refusal);
  runner::ScenarioRunOptions options;
  options.record_frames = false;
  try {
    return cell_result(cell, runner::run_scenario(cell.scenario, options));
  } catch (const ParameterError& e) {
    return unrun_cell(cell, "refused", e.what());
  }
}

json to_json(const CellResult& c) {
  return {{"index", c.index},
          {"hash", c.hash},
          {"values", key_values(c.values)},
          {"derived", key_values(c.derived)},
          {"outcome", c.outcome},
          {"verdict", c.verdict},
          {"reason", c.reason},
          {"true_impacts", c.true_impacts},
          {"measured_impacts", c.measured_impacts},
          {"clamped_commands", c.clamped_commands},
          {"end_time_s", number(c.end_time_s)},
          {"steady", steady_json(c.steady)}};
}

CellResult cell_from_json(const json& j) {
  CellResult c;
  c.index = j.at("index").get<int>();
  c.hash = j.at("hash").get<std::string>();
  c.values = key_values_from(j.at("values"));
  c.derived = key_values_from(j.at("derived"));
  c.outcome = j.at("outcome").get<std::string>();
  c.verdict = j.at("verdict").get<std::string>();
  c.reason = j.at("reason").get<std::string>();
  c.true_impacts = j.at("true_impacts").get<long long>();
  c.measured_impacts = j.at("measured_impacts").get<long long>();
  c.clamped_commands = j.at("clamped_commands").get<long long>();
  c.end_time_s = number_from(j.at("end_time_s"));
  c.steady = steady_from(j.at("steady"));
  return c;
}

}  // namespace wiper::sweep

#pragma once
// What one finished cell leaves behind: its identity (index, hash, values),
// the run's outcome and verdict, and the steady-state figures with their
// analytic predictions (runner/scenario_run.h). Written as cells/<index>.json
// (cell_store.h); nothing in it depends on the machine, the time or --jobs,
// so a merged sweep is the same bytes however it was run.

#include <string>

#include <nlohmann/json.hpp>

#include "analysis/sweep/cell_plan.h"
#include "runner/scenario_run.h"

namespace wiper::sweep {

struct CellResult {
  int index = 0;
  std::string hash;
  KeyValues values, derived;
  // completed, lost, controller-fault, plant-fault, sensor-fault (the loop's), refused (the cell cannot
  // run: its orbit does not exist), crashed (its process died on a signal).
  std::string outcome;
  // stabilised, completed, lost, fault (runner/scenario_run.h), refused, crashed.
  std::string verdict;
  std::string reason;
  long long true_impacts = 0, measured_impacts = 0, clamped_commands = 0;
  double end_time_s = NAN;
  runner::SteadyState steady;
};

CellResult cell_result(const PlannedCell& cell, const runner::ScenarioRun& run);
// A cell that did not run: outcome and verdict are both `outcome` (refused, crashed).
CellResult unrun_cell(const PlannedCell& cell, const std::string& outcome, const std::string& reason);

// Runs one cell (no frames recorded). A ParameterError from the run (e.g. the
// controller refusing an amplitude below the orbit's minimum) is a refused cell.
CellResult run_cell(const PlannedCell& cell);

nlohmann::json to_json(const CellResult& cell);
// Throws nlohmann::json::exception on a malformed record.
CellResult cell_from_json(const nlohmann::json& json);

}  // namespace wiper::sweep

#pragma once
// Writes a ScenarioRun to its run directory (docs/recording.md): the resolved
// scenario, impacts.csv, recording.json + trajectory.csv, reference.csv,
// summary.json and the plots, each written to a temporary name and renamed.
// What is written follows the scenario's output.write.

#include <filesystem>

#include <nlohmann/json.hpp>

#include "runner/scenario_run.h"

namespace wiper::runner {

// summary.json's content: outcome, reason, counts, steady-state figures with
// the analytic prediction beside each.
nlohmann::json summary_json(const ScenarioRun& run);

// Throws report::OutputError (unwritable directory, full disk) naming the file.
void write_run_directory(const ScenarioRun& run, const std::filesystem::path& directory);

}  // namespace wiper::runner

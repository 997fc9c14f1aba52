#pragma once
// The report of a run directory (`wiper run`, docs/recording.md): the
// outcome, the steady-state figures beside the analytic predictions, the
// player (recording.json + trajectory.csv), the video, the plots and the
// resolved scenario. Sections appear for the files the run wrote.

#include <filesystem>
#include <string>

#include "html_report/page.h"
#include "html_report/report_options.h"

namespace wiper::html_report {

// A run directory holds scenario.yaml (wiper run always writes it; the rest
// follows the scenario's output.write).
bool is_run_directory(const std::filesystem::path& dir);

Page run_page(const std::filesystem::path& dir, const std::string& display_dir, const ReportOptions& options);

}  // namespace wiper::html_report

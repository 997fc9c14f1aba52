#pragma once
// `wiper report DIR [--video FILE]`: writes DIR/report.html, one offline page
// for a run, a compare or a sweep directory (docs/report.md). `wiper run`,
// `wiper compare` and `wiper sweep` write it too unless given --no-report.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>

namespace wiper::cli {

void register_report_command(CLI::App& parent, std::function<int()>& action);

// The hook the other commands call after writing their directory: writes the
// report and returns the line to print ("report: DIR/report.html (N kB)").
std::string write_directory_report(const std::filesystem::path& dir, const std::filesystem::path& video = {});

}  // namespace wiper::cli

#pragma once
// The report of a sweep directory (`wiper sweep`, docs/sweeps.md): the
// counts per verdict, the agreement with the analytic region and its
// disagreements, the map over the region with each cell's verdict on hover
// and a link to its record, and the plots.

#include <filesystem>
#include <string>

#include "html_report/page.h"

namespace wiper::html_report {

Page sweep_page(const std::filesystem::path& dir, const std::string& display_dir);

}  // namespace wiper::html_report

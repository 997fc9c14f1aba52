#pragma once
// A sweep's stability map as an SVG the page holds inline: each cell of
// map.csv a rectangle coloured by what its run did, over the analytic
// region's edges (region_*.csv), with the cell's values, verdicts and
// spectral radius on hover (an SVG <title>) and a link to the cell's record
// (cells/<index>.json).

#include <filesystem>
#include <string>

namespace wiper::html_report {

// `x_label`, `y_label`: the map's keys (sweep.json's map.x, map.y).
// Throws ReportInputError naming map.csv's line of a malformed row.
std::string sweep_map_svg(const std::filesystem::path& dir, const std::string& display_dir, const std::string& x_label,
                          const std::string& y_label);

}  // namespace wiper::html_report

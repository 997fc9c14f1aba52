#pragma once
// The player's data: a run directory's recording (recording.json,
// trajectory.csv, docs/recording.md) and its true impacts (impacts.csv), read
// strictly and written as one JSON object the page embeds:
//   {"plant", "ghost", "frame_rate_hz", "geometry": {...},
//    "frames": {"t", "x", "y", "spin", "arm0", "arm1", "gx", "gy"},
//    "impacts": {"k", "t", "arm", "x", "y", "arm_position"},
//    "reference": {"k", "flight"}}
// Columns as arrays, null where the file has nan. Frame values are rounded
// to 1e-6 (a micrometre, a microradian, a microsecond: far below a pixel) to
// keep the page small; the impacts keep every digit.

#include <filesystem>
#include <string>

namespace wiper::html_report {

// Throws ReportInputError naming the file and line of anything malformed.
std::string recording_data_json(const std::filesystem::path& run_dir, const std::string& display_dir);

}  // namespace wiper::html_report

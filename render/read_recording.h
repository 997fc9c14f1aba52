#pragma once
// Reads a run directory's recording (docs/recording.md) strictly: every
// malformed file gives a RecordingError with file:line and what was expected,
// before anything is drawn.
//
//   recording.json   required (metadata, geometry)
//   trajectory.csv   required, `frames` rows, frame numbers 0, 1, 2, ...,
//                    times non-decreasing
//   impacts.csv      optional (no impact overlays without it); its `true` rows
//   reference.csv    optional (no reference flights in the chart without it); k from 2 by
//                    docs/recording.md, any first k >= 1 is read, then k
//                    must rise by one per row

#include <filesystem>
#include <string>

#include "render/recording.h"

namespace wiper::render {

Recording read_recording(const std::filesystem::path& run_directory);

// The pieces, for tests and for readers of a single file. `display` names the
// file in error messages.
RecordingMeta read_recording_json(const std::filesystem::path& file, const std::string& display);
std::vector<Frame> read_trajectory_csv(const std::filesystem::path& file, const std::string& display,
                                       const RecordingMeta& meta);
std::vector<RecordedImpact> read_impacts_csv(const std::filesystem::path& file, const std::string& display);
std::vector<double> read_reference_csv(const std::filesystem::path& file, const std::string& display);

}  // namespace wiper::render

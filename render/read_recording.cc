#include "render/read_recording.h"

#include <cmath>

#include "render/csv_reader.h"
#include "render/recording_error.h"

namespace wiper::render {

namespace {
constexpr int kMaxIndex = 100000000;
}

std::vector<Frame> read_trajectory_csv(const std::filesystem::path& file, const std::string& display,
                                       const RecordingMeta& meta) {
  CsvReader csv(file, display,
                {"frame", "t_s", "x_m", "y_m", "vx_mps", "vy_mps", "spin_rad", "arm0", "arm1", "ghost_x_m", "ghost_y_m"});
  const bool two_arms = meta.plant != PlantShape::kBall;
  std::vector<Frame> frames;
  while (csv.next_row()) {
    Frame f;
    f.index = csv.integer("frame", 0, kMaxIndex);
    if (f.index != static_cast<int>(frames.size()))
      csv.fail("frame " + std::to_string(f.index), "frame " + std::to_string(frames.size()) + " (frames numbered from 0, in order)");
    f.t_s = csv.number("t_s");
    if (!frames.empty() && f.t_s < frames.back().t_s)
      csv.fail("t_s goes back in time", "times that never decrease");
    f.x_m = csv.number("x_m");
    f.y_m = csv.number("y_m");
    f.vx_mps = csv.number("vx_mps", true);
    f.vy_mps = csv.number("vy_mps", true);
    f.spin_rad = csv.number("spin_rad", true);
    f.arm[0] = csv.number("arm0");
    f.arm[1] = csv.number("arm1", !two_arms);
    f.ghost_x_m = csv.number("ghost_x_m", true);
    f.ghost_y_m = csv.number("ghost_y_m", true);
    frames.push_back(f);
  }
  if (frames.empty()) csv.fail("no frames", "at least one row after the header");
  if (static_cast<int>(frames.size()) != meta.frames)
    throw RecordingError(display, 0, std::to_string(frames.size()) + " frames",
                         std::to_string(meta.frames) + " frames, as recording.json says");
  return frames;
}

std::vector<RecordedImpact> read_impacts_csv(const std::filesystem::path& file, const std::string& display) {
  // Only the columns drawn: the object's states (docs/recording.md) are not.
  CsvReader csv(file, display, {"source", "k", "t_s", "arm", "contact_position_m"});
  std::vector<RecordedImpact> impacts;
  while (csv.next_row()) {
    const std::string_view source = csv.text("source");
    if (source == "measured") continue;
    if (source != "true") csv.fail("source \"" + std::string(source.substr(0, 20)) + "\"", "true or measured");
    RecordedImpact impact;
    impact.k = csv.integer("k", 1, kMaxIndex);
    if (impact.k != static_cast<int>(impacts.size()) + 1)
      csv.fail("true impact k = " + std::to_string(impact.k), "k = " + std::to_string(impacts.size() + 1));
    impact.t_s = csv.number("t_s");
    if (!impacts.empty() && impact.t_s < impacts.back().t_s)
      csv.fail("t_s goes back in time", "true impacts in time order");
    impact.arm = csv.integer("arm", 0, 1);
    impact.contact_position_m = csv.number("contact_position_m", true);
    impacts.push_back(impact);
  }
  return impacts;
}

std::vector<double> read_reference_csv(const std::filesystem::path& file, const std::string& display) {
  CsvReader csv(file, display, {"k", "reference_flight_s"});
  std::vector<double> flights;  // [k - 1]
  while (csv.next_row()) {
    const int k = csv.integer("k", 1, kMaxIndex);
    if (!flights.empty() && k != static_cast<int>(flights.size()) + 1)
      csv.fail("k = " + std::to_string(k), "k = " + std::to_string(flights.size() + 1) + " (one row per impact, in order)");
    // The first row may start anywhere (k = 2 by docs/recording.md: the first impact ends no flight).
    flights.resize(static_cast<size_t>(k) - 1, NAN);
    flights.push_back(csv.number("reference_flight_s", true));
  }
  return flights;
}

Recording read_recording(const std::filesystem::path& run_directory) {
  const auto display = [&](const char* name) { return (run_directory / name).string(); };
  Recording recording;
  recording.meta = read_recording_json(run_directory / "recording.json", display("recording.json"));
  recording.frames = read_trajectory_csv(run_directory / "trajectory.csv", display("trajectory.csv"), recording.meta);
  if (std::filesystem::exists(run_directory / "impacts.csv"))
    recording.impacts = read_impacts_csv(run_directory / "impacts.csv", display("impacts.csv"));
  if (std::filesystem::exists(run_directory / "reference.csv"))
    recording.reference_flight_s = read_reference_csv(run_directory / "reference.csv", display("reference.csv"));
  return recording;
}

}  // namespace wiper::render

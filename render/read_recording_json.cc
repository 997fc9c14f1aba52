// recording.json: JSON syntax errors are located by line; a missing or wrong
// key by the line where the key appears (or the file, when it is missing).

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "render/read_recording.h"
#include "core/units.h"
#include "render/recording_error.h"

namespace wiper::render {

namespace {

using Json = nlohmann::json;

struct JsonSource {
  std::string display;
  std::string text;

  int line_of_offset(size_t offset) const {
    offset = std::min(offset, text.size());
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
  }
  // The line where "key" first appears, or 0 (the file) when it does not.
  int line_of_key(const std::string& key) const {
    const size_t at = text.find("\"" + key + "\"");
    return at == std::string::npos ? 0 : line_of_offset(at);
  }
  [[noreturn]] void fail(const std::string& key, const std::string& problem, const std::string& expected) const {
    throw RecordingError(display, line_of_key(key), key.empty() ? problem : key + ": " + problem, expected);
  }
};

const Json& member(const JsonSource& source, const Json& object, const std::string& key, const std::string& path) {
  const auto found = object.find(key);
  if (found == object.end()) source.fail(path, "missing", "the key \"" + key + "\" (docs/recording.md)");
  return *found;
}

double number(const JsonSource& source, const Json& object, const std::string& key, double lo, double hi,
              const std::string& unit, const std::string& path) {
  const Json& value = member(source, object, key, path);
  const std::string expected = "a number in [" + format_number(lo) + ", " + format_number(hi) + "] " + unit;
  if (!value.is_number()) source.fail(path, "is " + value.dump(), expected);
  const double x = value.get<double>();
  if (!std::isfinite(x) || x < lo || x > hi) source.fail(path, "is " + value.dump(), expected);
  return x;
}

std::string text(const JsonSource& source, const Json& object, const std::string& key,
                 const std::vector<std::string>& allowed, const std::string& path) {
  const Json& value = member(source, object, key, path);
  std::string expected = "one of";
  for (const std::string& a : allowed) expected.append(" \"").append(a).append("\"");
  if (!value.is_string()) source.fail(path, "is " + value.dump(), expected);
  const std::string s = value.get<std::string>();
  if (std::find(allowed.begin(), allowed.end(), s) == allowed.end()) source.fail(path, "is " + value.dump(), expected);
  return s;
}

RecordingGeometry read_geometry(const JsonSource& source, const Json& g) {
  constexpr double kHalfPi = kPi / 2;
  constexpr double kHuge = 1e3;  // metres: anything larger is not this machine
  RecordingGeometry out;
  out.theta_rad = number(source, g, "theta_rad", 0, kHalfPi, "rad", "theta_rad");
  out.incline_rad = number(source, g, "incline_rad", 0, kHalfPi, "rad", "incline_rad");
  out.pivot_separation_m = number(source, g, "pivot_separation_m", 0, kHuge, "m", "pivot_separation_m");
  out.arm_length_m = number(source, g, "arm_length_m", 1e-6, kHuge, "m", "arm_length_m");
  out.arm_width_m = number(source, g, "arm_width_m", 1e-6, kHuge, "m", "arm_width_m");
  out.arm_height_m = number(source, g, "arm_height_m", 1e-6, kHuge, "m", "arm_height_m");
  out.puck_radius_m = number(source, g, "puck_radius_m", 0, kHuge, "m", "puck_radius_m");
  out.puck_thickness_m = number(source, g, "puck_thickness_m", 0, kHuge, "m", "puck_thickness_m");
  out.table_width_m = number(source, g, "table_width_m", 1e-6, kHuge, "m", "table_width_m");
  out.table_length_m = number(source, g, "table_length_m", 1e-6, kHuge, "m", "table_length_m");
  out.table_origin_y_m = number(source, g, "table_origin_y_m", -kHuge, kHuge, "m", "table_origin_y_m");
  return out;
}

PlantShape shape_of(const std::string& name) {
  if (name == "wiper") return PlantShape::kWiper;
  if (name == "square-wedge") return PlantShape::kSquareWedge;
  return PlantShape::kBall;
}

}  // namespace

const char* to_string(PlantShape shape) {
  switch (shape) {
    case PlantShape::kWiper: return "wiper";
    case PlantShape::kSquareWedge: return "square-wedge";
    case PlantShape::kBall: return "ball";
  }
  return "?";
}

RecordingMeta read_recording_json(const std::filesystem::path& file, const std::string& display) {
  JsonSource source{display, {}};
  std::ifstream in(file, std::ios::binary);
  if (!in) throw RecordingError(display, 0, "cannot be read", "recording.json (docs/recording.md)");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  source.text = buffer.str();
  Json root;
  try {
    root = Json::parse(source.text);
  } catch (const Json::parse_error& e) {
    throw RecordingError(display, source.line_of_offset(e.byte > 0 ? e.byte - 1 : 0),
                         std::string("not valid JSON (") + e.what() + ")", "a JSON object");
  } catch (const Json::exception& e) {
    // A number too large for a double, for instance: nlohmann gives no position.
    throw RecordingError(display, 0, std::string("not readable JSON (") + e.what() + ")", "a JSON object");
  }
  if (!root.is_object()) source.fail("", "the document is not an object", "a JSON object");
  text(source, root, "format", {"wiper-recording"}, "format");
  RecordingMeta meta;
  meta.version = static_cast<int>(number(source, root, "version", 1, 1, "(this reader's version)", "version"));
  meta.plant = shape_of(text(source, root, "plant", {"wiper", "square-wedge", "ball"}, "plant"));
  if (const auto b = root.find("backend"); b != root.end() && b->is_string()) meta.backend = b->get<std::string>();
  if (const auto o = root.find("outcome"); o != root.end() && o->is_string()) meta.outcome = o->get<std::string>();
  meta.frame_rate_hz = number(source, root, "frame_rate_hz", 1e-3, 1e4, "Hz", "frame_rate_hz");
  const double frames = number(source, root, "frames", 1, 1e8, "rows", "frames");
  if (frames != std::floor(frames)) source.fail("frames", "is not a whole number", "the row count of trajectory.csv");
  meta.frames = static_cast<int>(frames);
  meta.t0_s = number(source, root, "t0_s", -1e9, 1e9, "s", "t0_s");
  meta.end_time_s = number(source, root, "end_time_s", meta.t0_s, 1e9, "s (not before t0_s)", "end_time_s");
  meta.ghost = text(source, root, "ghost", {"map", "exact-planar", "none"}, "ghost");
  const Json& geometry = member(source, root, "geometry", "geometry");
  if (!geometry.is_object()) source.fail("geometry", "is not an object", "an object of sizes in metres");
  meta.geometry = read_geometry(source, geometry);
  return meta;
}

}  // namespace wiper::render

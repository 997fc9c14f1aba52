#include "html_report/recording_data.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "html_report/csv_file.h"
#include "html_report/html.h"
#include "html_report/input_error.h"
#include "html_report/json_file.h"

namespace wiper::html_report {

namespace {

namespace fs = std::filesystem;

// Fixed-point with `decimals`, trailing zeros dropped: "0.25", "-1.5e-06" never.
std::string rounded(double value, int decimals) {
  if (!std::isfinite(value)) return "null";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  std::string text = buffer;
  if (text.find('.') != std::string::npos) {
    while (text.back() == '0') text.pop_back();
    if (text.back() == '.') text.pop_back();
  }
  if (text == "-0") text = "0";
  return text;
}

std::string array(const std::vector<double>& values, int decimals) {
  std::string text = "[";
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) text += ',';
    text += decimals < 0 ? exact_number(values[i]) : rounded(values[i], decimals);
  }
  return text + "]";
}

std::string quoted(const std::string& text) { return "\"" + text + "\""; }

std::string geometry(const JsonFile& recording) {
  static const char* const kKeys[] = {"theta_rad",      "incline_rad",    "pivot_separation_m", "arm_length_m",
                                      "arm_width_m",    "arm_height_m",   "puck_radius_m",      "puck_thickness_m",
                                      "table_width_m",  "table_length_m", "table_origin_y_m"};
  std::string text = "{";
  for (const char* key : kKeys) {
    const std::string path = std::string("geometry.") + key;
    const double value = recording.number(path);
    if (!std::isfinite(value)) recording.fail(path, "not finite", "a finite number");
    if (text.size() > 1) text += ',';
    text += quoted(key) + ":" + exact_number(value);
  }
  for (const char* key : {"table_width_m", "table_length_m", "arm_length_m"})
    if (recording.number(std::string("geometry.") + key) <= 0)
      recording.fail(std::string("geometry.") + key, "not positive", "a size > 0");
  return text + "}";
}

std::string frames(const fs::path& path, const std::string& display) {
  const CsvFile csv(path, display);
  std::vector<double> columns[8];
  static const char* const kColumns[] = {"t_s", "x_m", "y_m", "spin_rad", "arm0", "arm1", "ghost_x_m", "ghost_y_m"};
  for (size_t row = 0; row < csv.rows(); ++row)
    for (size_t c = 0; c < 8; ++c) columns[c].push_back(csv.number(row, kColumns[c], c != 0));
  for (size_t row = 1; row < csv.rows(); ++row)
    if (!(columns[0][row] >= columns[0][row - 1])) csv.fail(row, "column t_s goes back in time", "increasing times");
  if (csv.rows() == 0) throw ReportInputError(display, 0, "no frames", "one row per frame after the header");
  static const char* const kNames[] = {"t", "x", "y", "spin", "arm0", "arm1", "gx", "gy"};
  std::string text = "{";
  for (size_t c = 0; c < 8; ++c) text += std::string(c ? "," : "") + quoted(kNames[c]) + ":" + array(columns[c], 6);
  return text + "}";
}

std::string impacts(const fs::path& path, const std::string& display) {
  std::vector<double> k, t, arm, x, y, arm_position;
  if (fs::exists(path)) {
    const CsvFile csv(path, display);
    for (size_t row = 0; row < csv.rows(); ++row) {
      const std::string_view source = csv.text(row, "source");
      if (source == "measured") continue;
      if (source != "true") csv.fail(row, "column source: \"" + std::string(source) + "\"", "true or measured");
      k.push_back(static_cast<double>(csv.integer(row, "k")));
      t.push_back(csv.number(row, "t_s", false));
      const long which = csv.integer(row, "arm");
      if (which != 0 && which != 1) csv.fail(row, "column arm: " + std::to_string(which), "0 or 1");
      arm.push_back(static_cast<double>(which));
      x.push_back(csv.number(row, "x_m"));
      y.push_back(csv.number(row, "y_m"));
      arm_position.push_back(csv.number(row, "arm_position"));
      if (t.size() > 1 && t.back() < t[t.size() - 2]) csv.fail(row, "column t_s goes back in time", "increasing times");
    }
  }
  return "{\"k\":" + array(k, -1) + ",\"t\":" + array(t, -1) + ",\"arm\":" + array(arm, -1) + ",\"x\":" + array(x, -1) +
         ",\"y\":" + array(y, -1) + ",\"arm_position\":" + array(arm_position, -1) + "}";
}

std::string reference(const fs::path& path, const std::string& display) {
  std::vector<double> k, flight;
  if (fs::exists(path)) {
    const CsvFile csv(path, display);
    for (size_t row = 0; row < csv.rows(); ++row) {
      k.push_back(static_cast<double>(csv.integer(row, "k")));
      flight.push_back(csv.number(row, "reference_flight_s"));
    }
  }
  return "{\"k\":" + array(k, -1) + ",\"flight\":" + array(flight, -1) + "}";
}

}  // namespace

std::string recording_data_json(const fs::path& dir, const std::string& display_dir) {
  const auto shown = [&](const char* name) { return (fs::path(display_dir) / name).string(); };
  const JsonFile recording(dir / "recording.json", shown("recording.json"));
  if (recording.text("format") != "wiper-recording")
    recording.fail("format", "\"" + recording.text("format") + "\"", "\"wiper-recording\"");
  const std::string plant = recording.text("plant");
  if (plant != "wiper" && plant != "square-wedge" && plant != "ball")
    recording.fail("plant", "\"" + plant + "\"", "wiper, square-wedge or ball");
  const double rate = recording.number("frame_rate_hz");
  if (!(rate > 0)) recording.fail("frame_rate_hz", exact_number(rate), "a rate > 0");
  std::string text = "{\"plant\":" + quoted(plant) + ",\"ghost\":" + nlohmann::json(recording.text("ghost")).dump() +
                     ",\"frame_rate_hz\":" + exact_number(rate) + ",\"geometry\":" + geometry(recording);
  text += ",\"frames\":" + frames(dir / "trajectory.csv", shown("trajectory.csv"));
  text += ",\"impacts\":" + impacts(dir / "impacts.csv", shown("impacts.csv"));
  text += ",\"reference\":" + reference(dir / "reference.csv", shown("reference.csv"));
  return text + "}";
}

}  // namespace wiper::html_report

#pragma once
// A run recording as the renderer sees it (docs/recording.md): the metadata of
// recording.json, the frames of trajectory.csv, the true impacts of
// impacts.csv and the reference flight times of reference.csv. Plain data, in
// SI units with the unit in each name; read_recording.h fills it.

#include <cmath>
#include <string>
#include <vector>

namespace wiper::render {

enum class PlantShape { kWiper, kSquareWedge, kBall };
const char* to_string(PlantShape shape);

// What to draw, in the table-plane frame of analytic/planar_model.h.
struct RecordingGeometry {
  double theta_rad = 0;
  double incline_rad = 0;
  double pivot_separation_m = 0;
  double arm_length_m = 0;
  double arm_width_m = 0;
  double arm_height_m = 0;
  double puck_radius_m = 0;  // 0: a point puck (drawn with a visible size anyway)
  double puck_thickness_m = 0;
  double table_width_m = 0;
  double table_length_m = 0;
  double table_origin_y_m = 0;
};

struct RecordingMeta {
  int version = 1;
  PlantShape plant = PlantShape::kWiper;
  std::string backend;
  double frame_rate_hz = 30;
  int frames = 0;
  double t0_s = 0;
  double end_time_s = 0;
  std::string outcome;
  std::string ghost = "none";  // "map", "exact-planar" or "none"
  RecordingGeometry geometry;
};

// One row of trajectory.csv. NaN where a value does not exist.
struct Frame {
  int index = 0;
  double t_s = 0;
  double x_m = 0, y_m = 0;
  double vx_mps = 0, vy_mps = 0;
  double spin_rad = 0;
  double arm[2] = {0, NAN};
  double ghost_x_m = NAN, ghost_y_m = NAN;
  bool has_ghost() const { return std::isfinite(ghost_x_m) && std::isfinite(ghost_y_m); }
};

// One `true` row of impacts.csv (the measured rows are not drawn).
struct RecordedImpact {
  int k = 0;
  double t_s = 0;
  int arm = 0;
  double contact_position_m = NAN;
};

struct Recording {
  RecordingMeta meta;
  std::vector<Frame> frames;
  std::vector<RecordedImpact> impacts;       // true impacts, by time
  // [k - 1]: the reference flight time between impacts k - 1 and k (NaN for
  // k = 1 and where reference.csv gives none); empty without a reference.
  std::vector<double> reference_flight_s;
};

}  // namespace wiper::render

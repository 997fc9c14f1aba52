#pragma once
// Turns one frame of a recording into a Scene. Every size comes from the
// recording's geometry (recording.json): the unit meshes of models/ are
// scaled to it, so the picture always matches the physics. The only sizes of
// the drawing's own are said here, each derived from the geometry:
//   - the table's extent (table_extent.h: it holds the arms' reach and the
//     puck's flights) and its slab's thickness, 3% of its length;
//   - the air holes: a square grid of pitch 25 mm, holes of radius 2.5 mm (a
//     scale bar everywhere on the table; the pitch doubles until at most
//     20000 holes fit, for very large tables);
//   - pivots: shafts of radius 0.6 w and height 1.4 h; motors: cans of radius
//     1.25 w and height h on top of them (w, h the arm's width and height);
//   - a point puck (radius 0) is drawn with radius 2% of the table's length;
//   - in the "tilt" view, a floor a quarter of the table's length below it and
//     four legs of 3% of its width, so the slope reads at a glance.
// A ball recording is drawn on an upright board (incline 90 deg), the ball
// resting on the paddle's top face when its height equals the paddle's.

#include <Eigen/Core>

#include "render/mesh.h"
#include "render/recording.h"
#include "render/scene.h"
#include "render/table_extent.h"

namespace wiper::render {

// How long an arm's impact flash takes to fade [s].
inline constexpr double kFlashDuration_s = 0.25;

// Where an arm's inner face is in the table plane: it runs from `base` along
// `direction` for the arm's length; `normal` points into the workspace.
struct ArmPlacement {
  Eigen::Vector2d base = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
  Eigen::Vector2d normal = Eigen::Vector2d::UnitY();
};
ArmPlacement arm_placement(const RecordingMeta& meta, int arm, double position);

// The puck as drawn: its radius, thickness and the table-plane centre of a frame.
double drawn_puck_radius_m(const RecordingGeometry& geometry);
double drawn_puck_thickness_m(const RecordingGeometry& geometry);
Eigen::Vector2d drawn_puck_centre(const RecordingMeta& meta, double x_m, double y_m);
// The table plane's incline as drawn (90 deg for the ball).
double drawn_incline_rad(const RecordingMeta& meta);

// The air holes of the whole drawn table, one mesh (built once per recording).
Mesh air_hole_pattern(const TableExtent& table, const Mesh& unit_hole);

// The flash of `arm` at time t: 1 at an impact on it, fading linearly to 0
// over kFlashDuration_s.
double flash_intensity(const Recording& recording, int arm, double t_s);

// The scene of recorded frame `frame` on the drawn table `table`
// (table_extent.h: drawn_table(recording), computed once by the caller).
Scene build_scene(const Recording& recording, int frame, const Camera& camera, const TableExtent& table);
inline Scene build_scene(const Recording& recording, int frame, const Camera& camera) {
  return build_scene(recording, frame, camera, drawn_table(recording));
}

}  // namespace wiper::render

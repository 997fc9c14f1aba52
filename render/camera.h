#pragma once
// Cameras onto the recording's world, and the projection of a world point to
// the pixel where the renderer draws it (what the image tests compare with).
//
// World frame: z vertical (up), x horizontal along the table, y horizontal
// toward the table's top edge. The table plane is the world's xy plane turned
// about x by the incline, so a table-plane point (x, y) at height h above the
// surface is (x, y cos i - h sin i, y sin i + h cos i).
//
//   "table"  orthographic, straight onto the table plane (the view of the
//            maps and of the thesis's figures): x right, y (up the table) up;
//            one metre is the same number of pixels in both directions
//   "tilt"   perspective, from the front right and above: shows the slope

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "render/recording.h"
#include "render/table_extent.h"

namespace wiper::render {

// A rectangle of the image, in pixels from its top-left corner.
struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;
};

struct Camera {
  std::string name;
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();
  Viewport viewport;
  int image_width = 0, image_height = 0;
  // Unit vector toward the directional light, in the world frame: along the
  // table's normal for "table" (every top face at full colour, whatever the
  // plant's incline), from above, in front and to the right for "tilt".
  Eigen::Vector3d towards_light = Eigen::Vector3d::UnitZ();

  // The pixel position (x right, y down from the image's top-left corner; the
  // centre of pixel (i, j) is (i + 0.5, j + 0.5)) where `world` is drawn.
  Eigen::Vector2d project(const Eigen::Vector3d& world) const;
};

// The transform from table-plane coordinates (x, y, height along the normal)
// to the world.
Eigen::Affine3d table_to_world(double incline_rad);

std::vector<std::string> camera_names();
// Frames the drawn table `table` (of a plant of `geometry`) in `viewport` of
// an image of width x height. Throws ParameterError for an unknown name.
Camera make_camera(const std::string& name, const TableExtent& table, const RecordingGeometry& geometry,
                   PlantShape plant, int width, int height, const Viewport& viewport);
// Frames the recorded table of `geometry`.
inline Camera make_camera(const std::string& name, const RecordingGeometry& geometry, PlantShape plant, int width,
                          int height, const Viewport& viewport) {
  return make_camera(name, recorded_table(geometry), geometry, plant, width, height, viewport);
}

}  // namespace wiper::render

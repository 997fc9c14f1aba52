#include "render/camera.h"

#include <cmath>

#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::render {

namespace {

Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d orthographic(double half_width, double half_height, double near, double far) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 1 / half_width;
  m(1, 1) = 1 / half_height;
  m(2, 2) = -2 / (far - near);
  m(2, 3) = -(far + near) / (far - near);
  return m;
}

Eigen::Matrix4d perspective(double fov_y_rad, double aspect, double near, double far) {
  const double f = 1 / std::tan(fov_y_rad / 2);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2 * far * near / (near - far);
  m(3, 2) = -1;
  return m;
}

// The ball moves in a vertical plane: it is drawn on an upright board.
double drawn_incline(const RecordingGeometry& g, PlantShape plant) {
  return plant == PlantShape::kBall ? kPi / 2 : g.incline_rad;
}

}  // namespace

Eigen::Vector2d Camera::project(const Eigen::Vector3d& world) const {
  const Eigen::Vector4d clip = projection * view * world.homogeneous();
  const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
  return {viewport.x + (ndc.x() + 1) / 2 * viewport.width, viewport.y + (1 - ndc.y()) / 2 * viewport.height};
}

Eigen::Affine3d table_to_world(double incline_rad) {
  return Eigen::Affine3d(Eigen::AngleAxisd(incline_rad, Eigen::Vector3d::UnitX()));
}

std::vector<std::string> camera_names() { return {"table", "tilt"}; }

Camera make_camera(const std::string& name, const TableExtent& table, const RecordingGeometry& g, PlantShape plant,
                   int width, int height, const Viewport& viewport) {
  Camera camera;
  camera.name = name;
  camera.viewport = viewport;
  camera.image_width = width;
  camera.image_height = height;
  const Eigen::Affine3d to_world = table_to_world(drawn_incline(g, plant));
  const Eigen::Vector3d centre_table(0, table.origin_y_m + table.length_m / 2, 0);
  const Eigen::Vector3d centre = to_world * centre_table;
  const double aspect = static_cast<double>(viewport.width) / viewport.height;
  const double extent = std::hypot(table.width_m, table.length_m);
  if (name == "table") {
    // Look down the table's normal with the table's y as up; a 4% margin.
    const Eigen::Vector3d normal = to_world.linear() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d up = to_world.linear() * Eigen::Vector3d::UnitY();
    camera.view = look_at(centre + normal * extent, centre, up);
    camera.towards_light = normal;
    const double half_height = 0.52 * std::max(table.length_m, table.width_m / aspect);
    camera.projection = orthographic(half_height * aspect, half_height, 0.01 * extent, 3 * extent);
    return camera;
  }
  if (name == "tilt") {
    // From the right of the table's low edge and a little above it: the table
    // climbs away to the left, so the slope reads as a slope, and the arms'
    // height shows.
    const Eigen::Vector3d direction = Eigen::Vector3d(1.0, -0.8, 0.45).normalized();
    const double fov = 30.0 * kPi / 180;
    const double distance = 0.40 * extent / std::sin(fov / 2);
    camera.view = look_at(centre + direction * distance, centre, Eigen::Vector3d::UnitZ());
    camera.towards_light = Eigen::Vector3d(0.3, -0.45, 1.0).normalized();
    camera.projection = perspective(fov, aspect, 0.05 * distance, 3 * distance);
    return camera;
  }
  std::string allowed;
  for (const std::string& n : camera_names()) allowed.append(allowed.empty() ? "" : ", ").append(n);
  throw ParameterError("--camera", name, allowed);
}

}  // namespace wiper::render

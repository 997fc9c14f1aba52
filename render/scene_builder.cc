#include "render/scene_builder.h"

#include "core/units.h"

#include <algorithm>
#include <cmath>

namespace wiper::render {

namespace {

constexpr double kHolePitch_m = 0.025;
constexpr double kHoleRadius_m = 0.0025;
constexpr int kMaxHoles = 20000;
// Drawn just above the surface they lie on, so the depth test never hesitates.
constexpr double kLift_m = 3e-4;

Rgba mix(Rgba a, Rgba b, double t) {
  const auto f = static_cast<float>(t);
  return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f, a.a};
}

// A table-plane affine map with columns (ex, ey, ez) and origin `at`.
Eigen::Affine3d frame(const Eigen::Vector3d& ex, const Eigen::Vector3d& ey, const Eigen::Vector3d& ez,
                      const Eigen::Vector3d& at) {
  Eigen::Affine3d m = Eigen::Affine3d::Identity();
  m.linear().col(0) = ex;
  m.linear().col(1) = ey;
  m.linear().col(2) = ez;
  m.translation() = at;
  return m;
}

Eigen::Affine3d scaled_at(const Eigen::Vector3d& at, double sx, double sy, double sz) {
  return frame({sx, 0, 0}, {0, sy, 0}, {0, 0, sz}, at);
}

// The 3D view's cue for the slope: a floor under the table and four vertical
// legs from it to the slab's underside, so the table visibly climbs.
void add_stand(Scene& scene, const TableExtent& g, double incline_rad) {
  const double thickness = 0.03 * g.length_m, leg = 0.03 * g.width_m;
  const double s = std::sin(incline_rad), c = std::cos(incline_rad);
  const double y_low = g.origin_y_m, y_high = y_low + g.length_m;
  // The underside at table-plane y, in world (y, z).
  const auto under = [&](double y) { return Eigen::Vector2d(y * c + thickness * s, y * s - thickness * c); };
  const double floor_z = under(y_low).y() - 0.25 * g.length_m;
  const Eigen::Vector2d mid = (under(y_low) + under(y_high)) / 2;
  scene.items.push_back({Model::kTable,
                         scaled_at({0, mid.x() - 0.8 * g.length_m, floor_z}, 1.6 * g.width_m,
                                   1.6 * g.length_m, 0.02 * g.length_m),
                         palette::kFloor, true});
  for (double x : {-g.width_m / 2 + leg, g.width_m / 2})
    for (double y : {y_low + 2 * leg, y_high - leg}) {
      const Eigen::Vector2d top = under(y);
      scene.items.push_back({Model::kArm, scaled_at({x - leg, top.x(), floor_z}, leg, leg, top.y() - floor_z),
                             palette::kMotor, true});
    }
}

}  // namespace

double drawn_incline_rad(const RecordingMeta& meta) {
  return meta.plant == PlantShape::kBall ? kPi / 2 : meta.geometry.incline_rad;
}

double drawn_puck_radius_m(const RecordingGeometry& g) {
  return g.puck_radius_m > 0 ? g.puck_radius_m : 0.02 * g.table_length_m;
}

double drawn_puck_thickness_m(const RecordingGeometry& g) {
  return g.puck_thickness_m > 0 ? g.puck_thickness_m : 0.3 * drawn_puck_radius_m(g);
}

Eigen::Vector2d drawn_puck_centre(const RecordingMeta& meta, double x_m, double y_m) {
  if (meta.plant == PlantShape::kBall) return {0, y_m + drawn_puck_radius_m(meta.geometry)};
  return {x_m, y_m};
}

ArmPlacement arm_placement(const RecordingMeta& meta, int arm, double position) {
  const RecordingGeometry& g = meta.geometry;
  const double side = arm == 0 ? 1.0 : -1.0;  // the right arm is arm 0
  ArmPlacement p;
  switch (meta.plant) {
    case PlantShape::kBall:
      p.base = {-g.arm_length_m / 2, position};
      p.direction = {1, 0};
      p.normal = {0, 1};
      break;
    case PlantShape::kSquareWedge:
      // A sliding edge: fixed direction, moved by `position` along its inward normal.
      p.direction = {side * std::sin(g.theta_rad), std::cos(g.theta_rad)};
      p.normal = {-side * std::cos(g.theta_rad), std::sin(g.theta_rad)};
      p.base = position * p.normal;
      break;
    case PlantShape::kWiper: {
      // The arm makes theta - mu with the vertical (analytic/planar_model.h).
      const double a = g.theta_rad - position;
      p.base = {side * g.pivot_separation_m / 2, 0};
      p.direction = {side * std::sin(a), std::cos(a)};
      p.normal = {-side * std::cos(a), std::sin(a)};
      break;
    }
  }
  return p;
}

Mesh air_hole_pattern(const TableExtent& g, const Mesh& unit_hole) {
  double pitch = kHolePitch_m;
  const auto count = [&](double extent) { return static_cast<long>(std::floor(extent / pitch)); };
  while (count(g.width_m) * count(g.length_m) > kMaxHoles) pitch *= 2;
  const long nx = count(g.width_m), ny = count(g.length_m);
  const double radius = std::min(kHoleRadius_m, 0.2 * pitch) * pitch / kHolePitch_m;
  Mesh holes;
  for (long j = 0; j < ny; ++j)
    for (long i = 0; i < nx; ++i) {
      // Centred on the table, half a pitch from its edges at least.
      const double x = (static_cast<double>(i) - static_cast<double>(nx - 1) / 2) * pitch;
      const double y = g.origin_y_m + g.length_m / 2 + (static_cast<double>(j) - static_cast<double>(ny - 1) / 2) * pitch;
      holes.append(unit_hole, scaled_at({x, y, kLift_m}, radius, radius, 1).cast<float>());
    }
  return holes;
}

double flash_intensity(const Recording& recording, int arm, double t_s) {
  const auto after = std::upper_bound(recording.impacts.begin(), recording.impacts.end(), t_s,
                                      [](double t, const RecordedImpact& i) { return t < i.t_s; });
  for (auto it = after; it != recording.impacts.begin();) {
    --it;
    const double age = t_s - it->t_s;
    if (age > kFlashDuration_s) return 0;
    if (it->arm == arm) return 1 - age / kFlashDuration_s;
  }
  return 0;
}

Scene build_scene(const Recording& recording, int frame_index, const Camera& camera, const TableExtent& table) {
  const RecordingMeta& meta = recording.meta;
  const RecordingGeometry& g = meta.geometry;
  const Frame& f = recording.frames.at(static_cast<size_t>(frame_index));
  const Eigen::Affine3d to_world = table_to_world(drawn_incline_rad(meta));
  Scene scene;
  scene.camera = camera;
  const auto add = [&](Model model, const Eigen::Affine3d& in_table, Rgba colour, bool still = false) {
    scene.items.push_back({model, to_world * in_table, colour, still});
  };

  add(Model::kTable, scaled_at({0, table.origin_y_m, 0}, table.width_m, table.length_m, 0.03 * table.length_m),
      palette::kTable, true);
  add(Model::kAirHoles, Eigen::Affine3d::Identity(), palette::kAirHole, true);
  // The ball's upright board needs no cue for its slope.
  if (camera.name == "tilt" && meta.plant != PlantShape::kBall) add_stand(scene, table, drawn_incline_rad(meta));

  const int arms = meta.plant == PlantShape::kBall ? 1 : 2;
  for (int arm = 0; arm < arms; ++arm) {
    const ArmPlacement p = arm_placement(meta, arm, f.arm[arm]);
    const Rgba base = arm == 0 ? palette::kRightArm : palette::kLeftArm;
    const Eigen::Vector3d d(p.direction.x(), p.direction.y(), 0), n(p.normal.x(), p.normal.y(), 0);
    add(Model::kArm,
        frame(g.arm_length_m * d, g.arm_width_m * n, {0, 0, g.arm_height_m}, {p.base.x(), p.base.y(), 0}),
        mix(base, palette::kFlash, palette::kFlashMix * flash_intensity(recording, arm, f.t_s)));
    if (meta.plant == PlantShape::kWiper) {
      const double w = g.arm_width_m, h = g.arm_height_m;
      add(Model::kPivot, scaled_at({p.base.x(), p.base.y(), 0}, 0.6 * w, 0.6 * w, 1.4 * h), palette::kPivot);
      add(Model::kMotor, scaled_at({p.base.x(), p.base.y(), 1.4 * h}, 1.25 * w, 1.25 * w, h), palette::kMotor);
    }
  }

  const double r = drawn_puck_radius_m(g), t = drawn_puck_thickness_m(g);
  const Eigen::Vector2d c = drawn_puck_centre(meta, f.x_m, f.y_m);
  const double spin = std::isfinite(f.spin_rad) ? f.spin_rad : 0;
  const Eigen::Affine3d puck = Eigen::Translation3d(c.x(), c.y(), 0) * Eigen::AngleAxisd(spin, Eigen::Vector3d::UnitZ()) *
                               Eigen::Scaling(r, r, t);
  add(Model::kPuck, puck, palette::kPuck);
  add(Model::kPuckMark, puck, palette::kPuckMark);
  if (f.has_ghost()) {
    // Thinner than the puck, so that where the two overlap the truth is on top.
    const Eigen::Vector2d gc = drawn_puck_centre(meta, f.ghost_x_m, f.ghost_y_m);
    add(Model::kPuck, scaled_at({gc.x(), gc.y(), kLift_m}, r, r, 0.5 * t), palette::kGhost);
  }
  return scene;
}

}  // namespace wiper::render

// The scene is built from the recording's geometry alone: the unit meshes are
// scaled to the recorded sizes and posed where the recorded state says, for
// each plant shape; and the overlays say what the recording says.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/mesh.h"
#include "render/overlay.h"
#include "render/read_recording.h"
#include "render/render_error.h"
#include "render/scene_builder.h"
#include "synthetic_recording.h"

namespace wiper::render {
namespace {

Recording recording_of(const test::SyntheticRun& run) {
  const auto dir = run.write(test::fresh_render_directory("scene"));
  Recording r = read_recording(dir);
  std::filesystem::remove_all(dir);
  return r;
}

const DrawItem& first_item(const Scene& scene, Model model, int skip = 0) {
  for (const DrawItem& item : scene.items)
    if (item.model == model && skip-- == 0) return item;
  throw std::runtime_error("no such item");
}

Eigen::Vector3d in_table(const Recording& r, const Eigen::Vector3d& world) {
  return table_to_world(drawn_incline_rad(r.meta)).inverse() * world;
}

TEST(SceneBuilder, WiperArmsArePosedAndSizedByTheRecording) {
  const test::SyntheticRun run;
  const Recording r = recording_of(run);
  const Scene scene = build_scene(r, 7, make_camera("table", r.meta.geometry, r.meta.plant, 640, 360, {0, 0, 640, 288}));
  for (int arm = 0; arm < 2; ++arm) {
    const Eigen::Affine3d& m = first_item(scene, Model::kArm, arm).transform;
    const double a = run.theta_rad - run.arm(arm, 7);
    const double side = arm == 0 ? 1 : -1;
    // The unit arm's tip (1, 0, 0) lands L along the face from the pivot (+-d/2, 0).
    const Eigen::Vector3d tip = in_table(r, m * Eigen::Vector3d(1, 0, 0));
    EXPECT_NEAR(tip.x(), side * 0.05 + side * 0.6 * std::sin(a), 1e-12);
    EXPECT_NEAR(tip.y(), 0.6 * std::cos(a), 1e-12);
    // Its back (0, -1, 0) is the arm's width behind the face, its top the height above the table.
    const Eigen::Vector3d back = in_table(r, m * Eigen::Vector3d(0, -1, 1));
    EXPECT_NEAR((back.head<2>() - Eigen::Vector2d(side * 0.05, 0)).norm(), 0.02, 1e-12);
    EXPECT_NEAR(back.z(), 0.03, 1e-12);
  }
  const Eigen::Affine3d& puck = first_item(scene, Model::kPuck).transform;
  const Eigen::Vector3d rim = in_table(r, puck * Eigen::Vector3d(1, 0, 1));
  EXPECT_NEAR((rim.head<2>() - Eigen::Vector2d(run.x(7), run.y(7))).norm(), 0.03, 1e-12);
  EXPECT_NEAR(rim.z(), 0.01, 1e-12);
  // The spin turns the mark: the unit x axis points along the recorded spin.
  const Eigen::Vector3d mark = in_table(r, puck * Eigen::Vector3d(1, 0, 0)) - in_table(r, puck * Eigen::Vector3d(0, 0, 0));
  EXPECT_NEAR(std::atan2(mark.y(), mark.x()), run.spin(7), 1e-12);
  // Table, holes, 2 arms + 2 pivots + 2 motors, puck, mark, ghost.
  EXPECT_EQ(scene.items.size(), 11u);
}

TEST(SceneBuilder, SquareWedgeEdgesSlideAlongTheirNormals) {
  test::SyntheticRun run;
  run.plant = "square-wedge";
  run.theta_rad = std::numbers::pi / 4;
  const Recording r = recording_of(run);
  const ArmPlacement right = arm_placement(r.meta, 0, 0.02);
  EXPECT_NEAR(right.base.x(), -0.02 * std::cos(std::numbers::pi / 4), 1e-15);
  EXPECT_NEAR(right.base.y(), 0.02 * std::sin(std::numbers::pi / 4), 1e-15);
  EXPECT_NEAR(right.direction.dot(right.normal), 0, 1e-15);
  const Scene scene = build_scene(r, 0, make_camera("table", r.meta.geometry, r.meta.plant, 64, 64, {0, 0, 64, 48}));
  int pivots = 0;
  for (const DrawItem& item : scene.items) pivots += item.model == Model::kPivot || item.model == Model::kMotor;
  EXPECT_EQ(pivots, 0);  // sliding edges have no pivots
}

TEST(SceneBuilder, BallStandsOnItsPaddleOnAnUprightBoard) {
  test::SyntheticRun run;
  run.plant = "ball";
  const Recording r = recording_of(run);
  EXPECT_DOUBLE_EQ(drawn_incline_rad(r.meta), std::numbers::pi / 2);
  const ArmPlacement paddle = arm_placement(r.meta, 0, 0.1);
  EXPECT_EQ(paddle.base, Eigen::Vector2d(-0.3, 0.1));
  // The ball's lowest point is the recorded height.
  EXPECT_DOUBLE_EQ(drawn_puck_centre(r.meta, 0, 0.25).y() - drawn_puck_radius_m(r.meta.geometry), 0.25);
  const Scene scene = build_scene(r, 0, make_camera("tilt", r.meta.geometry, r.meta.plant, 64, 64, {0, 0, 64, 48}));
  int arms = 0;
  for (const DrawItem& item : scene.items) arms += item.model == Model::kArm;
  EXPECT_EQ(arms, 1);  // the paddle; no second arm, no table legs
}

TEST(SceneBuilder, PointPuckIsDrawnWithAVisibleSize) {
  RecordingGeometry g;
  g.table_length_m = 0.8;
  g.puck_radius_m = 0;
  EXPECT_DOUBLE_EQ(drawn_puck_radius_m(g), 0.016);
  g.puck_radius_m = 0.03;
  EXPECT_DOUBLE_EQ(drawn_puck_radius_m(g), 0.03);
}

TEST(SceneBuilder, AirHolesTileTheTableAtTheirPitch) {
  TableExtent g{1.1, 0.8, -0.1};
  Mesh hole;
  hole.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  hole.normals.assign(3, Eigen::Vector3f(0, 0, 1));
  hole.indices = {0, 1, 2};
  const Mesh holes = air_hole_pattern(g, hole);
  EXPECT_EQ(holes.triangle_count(), 44u * 32u);  // floor(1.1 / 25 mm) x floor(0.8 / 25 mm)
  for (const Eigen::Vector3f& p : holes.positions) {
    EXPECT_LE(std::abs(p.x()), 0.55f);
    EXPECT_GE(p.y(), -0.1f);
    EXPECT_LE(p.y(), 0.7f);
  }
  g.width_m = 50;
  g.length_m = 50;
  EXPECT_LE(air_hole_pattern(g, hole).triangle_count(), 20000u);  // the pitch grows on huge tables
}

TEST(SceneBuilder, FlashFadesLinearlyAndOnlyOnTheArmHit) {
  const Recording r = recording_of(test::SyntheticRun());  // impacts: right at 0.05 s, left at 0.50 s
  EXPECT_DOUBLE_EQ(flash_intensity(r, 0, 0.04), 0);
  EXPECT_DOUBLE_EQ(flash_intensity(r, 0, 0.05), 1);
  EXPECT_NEAR(flash_intensity(r, 0, 0.05 + kFlashDuration_s / 2), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(flash_intensity(r, 0, 0.05 + kFlashDuration_s + 1e-9), 0);
  EXPECT_DOUBLE_EQ(flash_intensity(r, 1, 0.06), 0);
  EXPECT_NEAR(flash_intensity(r, 1, 0.55), 1 - 0.05 / kFlashDuration_s, 1e-12);
}

TEST(Overlay, TextLineSaysTimeImpactAndFlights) {
  const Recording r = recording_of(test::SyntheticRun());
  EXPECT_EQ(overlay_text(r, 0.0), "t = 0.000 s   no impact yet");
  EXPECT_EQ(overlay_text(r, 0.1), "t = 0.100 s   impact 1 (right)   last flight -");
  EXPECT_EQ(overlay_text(r, 0.5), "t = 0.500 s   impact 2 (left)   last flight 0.4500 s (reference 0.4000 s)");
}

TEST(ModelFiles, EveryFileLoadsAtUnitSize) {
  const ModelSet models = load_models(default_models_directory());
  const auto extent = [&](Model m) {
    Eigen::AlignedBox3f box;
    for (const Eigen::Vector3f& p : mesh_of(models, m).positions) box.extend(p);
    return box;
  };
  for (const Mesh& mesh : models) {
    EXPECT_GT(mesh.triangle_count(), 0u);
    EXPECT_EQ(mesh.normals.size(), mesh.positions.size());
  }
  // The extents models/README.md documents.
  EXPECT_TRUE(extent(Model::kTable).isApprox(Eigen::AlignedBox3f(Eigen::Vector3f(-0.5f, 0, -1), Eigen::Vector3f(0.5f, 1, 0))));
  EXPECT_TRUE(extent(Model::kArm).isApprox(Eigen::AlignedBox3f(Eigen::Vector3f(0, -1, 0), Eigen::Vector3f(1, 0, 1))));
  EXPECT_TRUE(extent(Model::kPuck).isApprox(Eigen::AlignedBox3f(Eigen::Vector3f(-1, -1, 0), Eigen::Vector3f(1, 1, 1))));
  EXPECT_NEAR(extent(Model::kPuckMark).max().x(), 0.9f, 1e-6f);
  EXPECT_NEAR(extent(Model::kMotor).max().z(), 1.2f, 1e-6f);
}

TEST(ModelFiles, MissingFileIsNamed) {
  try {
    load_models("/nonexistent-models");
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-models/table.obj"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wiper::render

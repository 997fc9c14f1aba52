// Frames are validation, not decoration: drawn from a known recording, the
// puck appears where its recorded position projects (within 2 px), the arms
// at their recorded angles (within 0.5 deg), the spin mark at the recorded
// spin, the ghost where the analytic shadow is, and an arm flashes after an
// impact on it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "image_probe.h"
#include "render/frame_renderer.h"
#include "render/png_writer.h"
#include "render/read_recording.h"
#include "render/scene_builder.h"
#include "synthetic_recording.h"

namespace wiper::render {
namespace {

using test::SyntheticRun;

class FrameImage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    run_ = new SyntheticRun;
    directory_ = new std::filesystem::path(run_->write(test::fresh_render_directory("image")));
    recording_ = new Recording(read_recording(*directory_));
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*directory_);
    delete recording_;
    delete directory_;
    delete run_;
  }
  static Eigen::Vector3d on_table(double x, double y, double height = 0) {
    return table_to_world(drawn_incline_rad(recording_->meta)) * Eigen::Vector3d(x, y, height);
  }
  // The measured image angle of `arm` against the projection of its recorded direction [deg].
  static double arm_angle_error_deg(const FrameRenderer& renderer, const Image& image, int arm, int frame) {
    const ArmPlacement p = arm_placement(recording_->meta, arm, recording_->frames[static_cast<size_t>(frame)].arm[arm]);
    const Camera& camera = renderer.camera();
    const Eigen::Vector2d pivot = camera.project(on_table(p.base.x(), p.base.y()));
    const Eigen::Vector2d tip = camera.project(on_table(p.base.x() + 0.6 * p.direction.x(), p.base.y() + 0.6 * p.direction.y()));
    const double length_px = (tip - pivot).norm();
    // The pixels along the arm away from the pivot and motor, and short of its end.
    std::vector<Eigen::Vector2d> along;
    for (const Eigen::Vector2d& q : test::pixels_where(image, renderer.layout().scene, arm == 0 ? test::is_right_arm : test::is_left_arm)) {
      const double s = (q - pivot).dot((tip - pivot) / length_px);
      if (s > 0.25 * length_px && s < 0.95 * length_px) along.push_back(q);
    }
    EXPECT_GT(along.size(), 1000u) << "arm " << arm << " barely visible";
    const double expected = std::atan2(-(tip - pivot).y(), (tip - pivot).x());
    return test::line_angle_difference(test::principal_angle(along), expected) * 180 / std::numbers::pi;
  }

  static SyntheticRun* run_;
  static std::filesystem::path* directory_;
  static Recording* recording_;
};

SyntheticRun* FrameImage::run_ = nullptr;
std::filesystem::path* FrameImage::directory_ = nullptr;
Recording* FrameImage::recording_ = nullptr;

// Frames away from the impacts' flashes (impacts at 0.05 s and 0.50 s, flashes
// of 0.25 s).
constexpr int kQuietFrames[] = {0, 10, 13, 14};
constexpr Antialiasing kEveryAntialiasing[] = {Antialiasing::kEdgeFilter, Antialiasing::kMultisample,
                                               Antialiasing::kNone};

TEST_F(FrameImage, PuckCentroidMatchesTheProjectionOfItsRecordedPosition) {
  for (Antialiasing antialiasing : kEveryAntialiasing) {
    FrameRenderer renderer(*recording_, {1280, 720, "table", antialiasing, {}});
    double worst = 0;
    for (int frame : kQuietFrames) {
      const Image image = renderer.render(frame);
      const auto puck = test::pixels_where(image, renderer.layout().scene, test::is_puck);
      ASSERT_GT(puck.size(), 500u) << "frame " << frame;
      const Eigen::Vector2d expected = renderer.camera().project(on_table(run_->x(frame), run_->y(frame)));
      const Eigen::Vector2d measured = test::centroid(puck);
      EXPECT_LT((measured - expected).norm(), 2.0) << to_string(antialiasing) << ", frame " << frame << ": measured "
                                                    << measured.transpose() << ", projected " << expected.transpose();
      worst = std::max(worst, (measured - expected).norm());
    }
    std::printf("table view, 1280x720, %s: puck centroid within %.3f px of the projection\n", to_string(antialiasing),
                worst);
  }
}

TEST_F(FrameImage, ArmAnglesMatchTheRecordedPositions) {
  for (Antialiasing antialiasing : kEveryAntialiasing) {
    FrameRenderer renderer(*recording_, {1280, 720, "table", antialiasing, {}});
    double worst = 0;
    for (int frame : kQuietFrames) {
      const Image image = renderer.render(frame);
      for (int arm = 0; arm < 2; ++arm) {
        const double error = arm_angle_error_deg(renderer, image, arm, frame);
        EXPECT_LT(error, 0.5) << to_string(antialiasing) << ", frame " << frame << ", arm " << arm;
        worst = std::max(worst, error);
      }
    }
    std::printf("table view, 1280x720, %s: arm angles within %.4f deg of the recorded ones\n", to_string(antialiasing),
                worst);
  }
}

TEST_F(FrameImage, TheArmsMoveBetweenFramesAsRecorded) {
  // The check above could pass with arms frozen at a pose that happens to be
  // right; the recorded positions differ by degrees across these frames.
  ASSERT_GT(std::abs(run_->arm(0, 18) - run_->arm(0, 0)), 5 * std::numbers::pi / 180);
  FrameRenderer renderer(*recording_, {1280, 720, "table", Antialiasing::kEdgeFilter, {}});
  const Image first = renderer.render(0);
  const Image last = renderer.render(18);
  EXPECT_LT(arm_angle_error_deg(renderer, first, 0, 0), 0.5);
  EXPECT_LT(arm_angle_error_deg(renderer, last, 0, 18), 0.5);
}

TEST_F(FrameImage, SpinMarkPointsAlongTheRecordedSpin) {
  FrameRenderer renderer(*recording_, {1280, 720, "table", Antialiasing::kEdgeFilter, {}});
  for (int frame : kQuietFrames) {
    const Image image = renderer.render(frame);
    const Eigen::Vector2d centre = renderer.camera().project(on_table(run_->x(frame), run_->y(frame)));
    const Eigen::Vector2d mark = test::centroid(test::pixels_where(image, renderer.layout().scene, test::is_mark));
    const double measured = std::atan2(-(mark - centre).y(), (mark - centre).x());
    const double error = std::remainder(measured - run_->spin(frame), 2 * std::numbers::pi);
    EXPECT_LT(std::abs(error) * 180 / std::numbers::pi, 2.0) << "frame " << frame;
    std::printf("frame %d: spin mark at %.2f deg from the recorded spin\n", frame, error * 180 / std::numbers::pi);
  }
}

TEST_F(FrameImage, GhostIsDrawnWhereTheShadowIs) {
  FrameRenderer renderer(*recording_, {1280, 720, "table", Antialiasing::kEdgeFilter, {}});
  for (int frame : {10, 18}) {
    const Image image = renderer.render(frame);
    const auto ghost = test::pixels_where(image, renderer.layout().scene, test::is_ghost);
    ASSERT_GT(ghost.size(), 500u) << "frame " << frame;
    const Eigen::Vector2d expected = renderer.camera().project(on_table(run_->ghost_x(frame), run_->ghost_y(frame)));
    EXPECT_LT((test::centroid(ghost) - expected).norm(), 2.0) << "frame " << frame;
  }
}

TEST_F(FrameImage, AnArmFlashesAfterAnImpactOnIt) {
  // Impact 2 is on the left arm at 0.50 s: frame 15 (0.500 s) flashes it; frame 13 does not.
  FrameRenderer renderer(*recording_, {640, 360, "table", Antialiasing::kEdgeFilter, {}});
  const auto brightness = [&](int frame, int arm) {
    const ArmPlacement p = arm_placement(recording_->meta, arm, recording_->frames[static_cast<size_t>(frame)].arm[arm]);
    const Eigen::Vector2d mid = p.base + 0.5 * 0.6 * p.direction - 0.01 * p.normal;  // mid-length, mid-width
    const Eigen::Vector2d px = renderer.camera().project(on_table(mid.x(), mid.y(), 0.03));
    const Rgb c = renderer.render(frame).at(static_cast<int>(px.x()), static_cast<int>(px.y()));
    return c.r + c.g + c.b;
  };
  EXPECT_GT(brightness(15, 1), brightness(13, 1) + 300);
  EXPECT_NEAR(brightness(15, 0), brightness(13, 0), 10);  // the other arm keeps its colour
}

TEST_F(FrameImage, TiltViewPutsThePuckTopWhereItsCentreProjects) {
  // In perspective the puck shows its rim too, so the test looks at its top
  // face alone: the pixels of the top's own shade (its normal is the table's,
  // lit at 0.974 of full colour; the rim, lit from the side, is never as
  // bright), and the spin mark on it.
  const auto is_top = [](Rgb c) {
    return (std::abs(c.r - 214) <= 10 && std::abs(c.g - 32) <= 10 && std::abs(c.b - 25) <= 10) || test::is_mark(c);
  };
  FrameRenderer renderer(*recording_, {1280, 720, "tilt", Antialiasing::kEdgeFilter, {}});
  double worst = 0;
  for (int frame : kQuietFrames) {
    const Image image = renderer.render(frame);
    const auto top = test::pixels_where(image, renderer.layout().scene, is_top);
    ASSERT_GT(top.size(), 100u) << "frame " << frame;
    const double thickness = recording_->meta.geometry.puck_thickness_m;
    const Eigen::Vector2d expected = renderer.camera().project(on_table(run_->x(frame), run_->y(frame), thickness));
    const double error = (test::centroid(top) - expected).norm();
    EXPECT_LT(error, 2.0) << "frame " << frame;
    worst = std::max(worst, error);
  }
  std::printf("tilt view, 1280x720: puck top centroid within %.3f px of the projection\n", worst);
}

TEST_F(FrameImage, AntialiasingBlendsEdgesAndNoneLeavesThemHard) {
  // A row of pixels across the right arm's middle: without anti-aliasing
  // every pixel is table, hole or arm; with it the arm's two edges blend.
  const auto blended_pixels = [&](Antialiasing antialiasing) {
    FrameRenderer renderer(*recording_, {1280, 720, "table", antialiasing, {}});
    const int frame = 10;
    const Image image = renderer.render(frame);
    const ArmPlacement p = arm_placement(recording_->meta, 0, recording_->frames[frame].arm[0]);
    const Eigen::Vector2d mid = p.base + 0.3 * p.direction - 0.01 * p.normal;
    const Eigen::Vector2d px = renderer.camera().project(on_table(mid.x(), mid.y()));
    const Rgb table = image.at(static_cast<int>(px.x()) - 40, static_cast<int>(px.y()));
    const Rgb arm = image.at(static_cast<int>(px.x()), static_cast<int>(px.y()));
    const auto near = [](Rgb a, Rgb b) { return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b) < 24; };
    const auto is_hole = [](Rgb c) { return c.r == c.g && c.g == c.b && c.r < 120; };
    int blended = 0;
    for (int x = static_cast<int>(px.x()) - 30; x <= static_cast<int>(px.x()) + 30; ++x) {
      const Rgb c = image.at(x, static_cast<int>(px.y()));
      if (!near(c, table) && !near(c, arm) && !is_hole(c)) ++blended;
    }
    return blended;
  };
  EXPECT_EQ(blended_pixels(Antialiasing::kNone), 0);
  EXPECT_GE(blended_pixels(Antialiasing::kEdgeFilter), 2);
  EXPECT_GE(blended_pixels(Antialiasing::kMultisample), 2);
}

TEST_F(FrameImage, SameRecordingSameBytes) {
  FrameRenderer a(*recording_, {320, 180, "table", Antialiasing::kEdgeFilter, {}});
  FrameRenderer b(*recording_, {320, 180, "table", Antialiasing::kEdgeFilter, {}});
  EXPECT_EQ(a.render(7).pixels, b.render(7).pixels);
}

TEST_F(FrameImage, TheStillBackgroundChangesNoByte) {
  // Drawing the table once and copying it into every frame (and filtering
  // again only where a frame differs from it) gives the frames drawn whole.
  for (Antialiasing antialiasing : kEveryAntialiasing)
    for (const char* camera : {"table", "tilt"}) {
      FrameRendererOptions whole{640, 360, camera, antialiasing, {}};
      whole.cache_still_items = false;
      FrameRenderer cached(*recording_, {640, 360, camera, antialiasing, {}});
      FrameRenderer uncached(*recording_, whole);
      for (int frame : {0, 5, 10, 15, 18})
        EXPECT_EQ(cached.render(frame).pixels, uncached.render(frame).pixels)
            << to_string(antialiasing) << ", " << camera << ", frame " << frame;
      EXPECT_EQ(cached.still_draws(), 1);
      EXPECT_EQ(uncached.still_draws(), 0);
    }
}

TEST_F(FrameImage, PngFrameRoundTrips) {
  FrameRenderer renderer(*recording_, {320, 180, "tilt", Antialiasing::kNone, {}});
  const Image image = renderer.render(3);
  const auto file = *directory_ / "frame.png";
  write_png(file, image);
  const Image back = read_png(file);
  EXPECT_EQ(back.width, 320);
  EXPECT_EQ(back.height, 180);
  EXPECT_EQ(back.pixels, image.pixels);
}

}  // namespace
}  // namespace wiper::render

// The video explains itself: the drawn table holds what moves on it, the
// legend says what each colour is (in the colours the picture uses), the
// units are lower case, and the flight chart has labelled axes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "image_probe.h"
#include "render/bitmap_font.h"
#include "render/frame_renderer.h"
#include "render/legend.h"
#include "render/overlay.h"
#include "render/palette.h"
#include "render/read_recording.h"
#include "render/scene_builder.h"
#include "render/table_extent.h"
#include "synthetic_recording.h"

namespace wiper::render {
namespace {

Recording recording_of(const test::SyntheticRun& run) {
  const auto dir = run.write(test::fresh_render_directory("legibility"));
  Recording r = read_recording(dir);
  std::filesystem::remove_all(dir);
  return r;
}

// Long arms, as the main job's (1.2 m on a recorded table of 1.1 x 0.8 m).
test::SyntheticRun long_arms() {
  test::SyntheticRun run;
  run.arm_length_m = 1.2;
  return run;
}

bool inside(const TableExtent& t, double x, double y, double margin) {
  return std::abs(x) <= t.width_m / 2 - margin && y >= t.origin_y_m + margin && y <= t.origin_y_m + t.length_m - margin;
}

TEST(TableExtent, HoldsTheArmsReachAndThePuckWithAMargin) {
  const test::SyntheticRun run = long_arms();
  const Recording r = recording_of(run);
  const TableExtent table = drawn_table(r);
  const RecordingGeometry& g = r.meta.geometry;
  // The recorded table is too small for these arms ...
  const ArmPlacement first = arm_placement(r.meta, 0, run.arm(0, 0));
  const Eigen::Vector2d tip = first.base + g.arm_length_m * first.direction;
  ASSERT_FALSE(inside(recorded_table(g), tip.x(), tip.y(), 0));
  // ... the drawn one holds every arm corner and every puck position, with
  // the margin (5% of the moving things' extent, at least 6 cm here) inside.
  double widest = 0;
  for (int f = 0; f < run.frames; ++f) {
    for (int arm = 0; arm < 2; ++arm) {
      const ArmPlacement p = arm_placement(r.meta, arm, run.arm(arm, f));
      for (double along : {0.0, g.arm_length_m})
        for (double behind : {0.0, g.arm_width_m}) {
          const Eigen::Vector2d c = p.base + along * p.direction - behind * p.normal;
          EXPECT_TRUE(inside(table, c.x(), c.y(), 0.06)) << "frame " << f << ", arm " << arm << ": " << c.transpose();
          widest = std::max(widest, std::abs(c.x()));
        }
    }
    EXPECT_TRUE(inside(table, run.x(f), run.y(f), 0.06 + run.puck_radius_m)) << "frame " << f;
  }
  // And it is no larger than that needs: the margin is 5%, not more.
  EXPECT_LT(table.width_m / 2, widest + 0.06 * 2 * widest + 0.03);
  // The recorded table stays inside the drawn one.
  EXPECT_GE(table.width_m, g.table_width_m);
  EXPECT_LE(table.origin_y_m, g.table_origin_y_m);
  EXPECT_GE(table.origin_y_m + table.length_m, g.table_origin_y_m + g.table_length_m);
}

TEST(TableExtent, ALostPuckCannotShrinkThePicture) {
  test::SyntheticRun run;
  run.vy_mps = 60;  // flies 30 m up the table in 0.6 s
  const Recording r = recording_of(run);
  const TableExtent table = drawn_table(r);
  EXPECT_LE(table.length_m, kTableMaxGrowth * r.meta.geometry.table_length_m + 1e-12);
  EXPECT_LE(table.width_m, kTableMaxGrowth * r.meta.geometry.table_width_m + 1e-12);
}

// The grey of the table's top face (not its air holes).
bool is_table(Rgb c) { return c.r == c.g && c.g == c.b && c.r > 190; }

TEST(TableExtent, TheRenderedTableHoldsTheArmsInEveryFrame) {
  const test::SyntheticRun run = long_arms();
  const Recording r = recording_of(run);
  FrameRenderer renderer(r, {1280, 720, "table", Antialiasing::kEdgeFilter, {}});
  const Viewport& scene = renderer.layout().scene;
  for (int frame : {0, 9, 13}) {
    const Image image = renderer.render(frame);
    // The table's pixel rectangle is the projection of the drawn table.
    const auto table_pixels = test::pixels_where(image, scene, is_table);
    ASSERT_GT(table_pixels.size(), 10000u);
    Eigen::AlignedBox2d measured;
    for (const Eigen::Vector2d& p : table_pixels) measured.extend(p);
    const TableExtent& t = renderer.table();
    const Eigen::Affine3d to_world = table_to_world(drawn_incline_rad(r.meta));
    const Eigen::Vector2d low_left = renderer.camera().project(to_world * Eigen::Vector3d(-t.width_m / 2, t.origin_y_m, 0));
    const Eigen::Vector2d high_right =
        renderer.camera().project(to_world * Eigen::Vector3d(t.width_m / 2, t.origin_y_m + t.length_m, 0));
    EXPECT_NEAR(measured.min().x(), low_left.x(), 2.0);
    EXPECT_NEAR(measured.max().x(), high_right.x(), 2.0);
    EXPECT_NEAR(measured.min().y(), high_right.y(), 2.0);
    EXPECT_NEAR(measured.max().y(), low_left.y(), 2.0);
    // Every arm pixel lies on the table, at least 10 px from its edges.
    for (const auto& is_arm : {test::PixelTest(test::is_right_arm), test::PixelTest(test::is_left_arm)}) {
      const auto arm = test::pixels_where(image, scene, is_arm);
      ASSERT_GT(arm.size(), 1000u);
      Eigen::AlignedBox2d box;
      for (const Eigen::Vector2d& p : arm) box.extend(p);
      EXPECT_GT(box.min().x(), measured.min().x() + 10) << "frame " << frame;
      EXPECT_LT(box.max().x(), measured.max().x() - 10) << "frame " << frame;
      EXPECT_GT(box.min().y(), measured.min().y() + 10) << "frame " << frame;
      EXPECT_LT(box.max().y(), measured.max().y() - 10) << "frame " << frame;
    }
  }
}

TEST(Legend, NamesEveryColourOfThePicture) {
  const Recording r = recording_of(test::SyntheticRun());
  std::vector<std::string> texts;
  for (const LegendEntry& e : legend_entries(r)) texts.push_back(e.text);
  const std::vector<std::string> expected = {"puck (simulated)", "ghost: exact planar model, same commands",
                                             "right arm", "left arm", "just hit: an impact",
                                             "measured flight (chart)", "reference flight (chart)"};
  EXPECT_EQ(texts, expected);
  test::SyntheticRun ball;
  ball.plant = "ball";
  Recording b = recording_of(ball);
  for (Frame& f : b.frames) f.ghost_x_m = NAN;  // a ghost that lost its object at once
  b.reference_flight_s.clear();
  texts.clear();
  for (const LegendEntry& e : legend_entries(b)) texts.push_back(e.text);
  EXPECT_EQ(texts, (std::vector<std::string>{"ball (simulated)", "paddle", "just hit: an impact", "measured flight (chart)"}));
}

TEST(Legend, IsDrawnInTheBandInThePicturesColours) {
  const Recording r = recording_of(test::SyntheticRun());
  FrameRenderer renderer(r, {1280, 720, "table", Antialiasing::kEdgeFilter, {}});
  const Image image = renderer.render(10);
  const OverlayPainter painter(r);
  const BandLayout band = painter.band_layout(renderer.layout());
  ASSERT_EQ(band.legend.size(), 7u) << "the legend does not fit the band";
  // Each swatch is classified as what it names by the colour tests the other
  // image tests use on the picture itself.
  const std::vector<test::PixelTest> classes = {test::is_puck, test::is_ghost, test::is_right_arm, test::is_left_arm};
  for (size_t i = 0; i < classes.size(); ++i) {
    const Viewport& s = band.legend[i].swatch;
    const Rgb centre = image.at(s.x + s.width / 2, s.y + s.height / 2);
    EXPECT_TRUE(classes[i](centre)) << band.legend[i].entry.text;
    EXPECT_GE(s.y, renderer.layout().band.y) << "the legend covers the picture";
  }
  // The text of every entry is drawn: text-coloured pixels right of each swatch.
  for (const PlacedLegendEntry& p : band.legend) {
    int ink = 0;
    const int width = text_width(p.entry.text, renderer.layout().text_scale);
    for (int y = p.text_y; y < p.text_y + kCellHeight * renderer.layout().text_scale; ++y)
      for (int x = p.text_x; x < p.text_x + width; ++x) {
        const Rgb c = image.at(x, y);
        ink += c.r == palette::kText.r && c.g == palette::kText.g && c.b == palette::kText.b;
      }
    EXPECT_GT(ink, 10 * static_cast<int>(p.entry.text.size())) << p.entry.text;
  }
  // The legend, the chart and the text line do not overlap.
  const int legend_left = band.legend.front().swatch.x;
  EXPECT_LT(band.chart.x + band.chart.width, legend_left);
  EXPECT_GT(band.chart.y, band.text.y + band.text.height);
}

TEST(Font, LowerCaseLettersHaveTheirOwnGlyphs) {
  for (char c = 'a'; c <= 'z'; ++c) EXPECT_TRUE(has_glyph(c)) << c;
  // "s" and "S" draw differently, so "t = 30.720 s" reads as written.
  Image lower(12, 12), upper(12, 12);
  draw_text(lower, 0, 0, "s", {255, 255, 255});
  draw_text(upper, 0, 0, "S", {255, 255, 255});
  EXPECT_NE(lower.pixels, upper.pixels);
  // Every character the overlay and the legend write has a glyph.
  const Recording r = recording_of(test::SyntheticRun());
  std::string all = overlay_text(r, 0.5) + "flight before impact k [s], yellow: now impact k 0123456789.";
  for (const LegendEntry& e : legend_entries(r)) all += e.text;
  for (char c : all) EXPECT_TRUE(has_glyph(c)) << "'" << c << "'";
}

TEST(FlightChart, TicksAreNiceAndInsideTheRange) {
  const std::vector<double> ticks = flight_ticks(0.8364, 0.9823);
  ASSERT_GE(ticks.size(), 2u);
  ASSERT_LE(ticks.size(), 5u);
  for (double t : ticks) {
    EXPECT_GE(t, 0.8364);
    EXPECT_LE(t, 0.9823);
  }
  EXPECT_NEAR(ticks[1] - ticks[0], 0.05, 1e-12);
  EXPECT_EQ(tick_label(ticks[0], 0.05), "0.85");
  EXPECT_EQ(tick_label(0.4, 0.1), "0.4");
  EXPECT_EQ(tick_label(12, 5), "12");
  for (const auto& [low, high] : {std::pair{0.0, 1.0}, {0.31, 0.33}, {2.0, 47.0}, {0.9, 0.90001}}) {
    const std::vector<double> t = flight_ticks(low, high);
    EXPECT_GE(t.size(), 1u) << low << " .. " << high;
    EXPECT_LE(t.size(), 5u) << low << " .. " << high;
  }
}

TEST(FlightChart, AxesAreLabelled) {
  const Recording r = recording_of(test::SyntheticRun());
  FrameRenderer renderer(r, {1280, 720, "table", Antialiasing::kEdgeFilter, {}});
  const Image image = renderer.render(18);
  const OverlayPainter painter(r);
  const BandLayout band = painter.band_layout(renderer.layout());
  const auto ink_in = [&](int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const Rgb c = image.at(x, y);
        n += c.r == palette::kText.r && c.g == palette::kText.g && c.b == palette::kText.b;
      }
    return n;
  };
  const Viewport& c = band.chart;
  EXPECT_GT(ink_in(band.content.x, c.y - 4, c.x, c.y + c.height + 4), 40) << "no flight-time labels";
  EXPECT_GT(ink_in(c.x, c.y + c.height + 1, c.x + c.width, band.content.y + band.content.height), 40) << "no impact numbers";
  EXPECT_GT(ink_in(band.content.x, band.content.y, c.x + c.width, c.y), 100) << "no chart title";
  // The labels are the ticks of the chart's fixed range.
  const std::vector<double> ticks = flight_ticks(painter.low_s(), painter.high_s());
  EXPECT_GE(ticks.size(), 2u);
}

}  // namespace
}  // namespace wiper::render

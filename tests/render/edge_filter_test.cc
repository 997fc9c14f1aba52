// The edge filter softens edges and leaves everything else alone.

#include <gtest/gtest.h>

#include "render/edge_filter.h"
#include "render/offscreen_context.h"
#include "render/render_error.h"

namespace wiper::render {
namespace {

Image square(int size, int lo, int hi) {
  Image image(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) image.set(x, y, (x >= lo && x < hi && y >= lo && y < hi) ? Rgb{200, 40, 30} : Rgb{199, 199, 199});
  return image;
}

TEST(EdgeFilter, FlatImageIsUnchanged) {
  Image image(32, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 32; ++x) image.set(x, y, {120, 130, 140});
  const Image before = image;
  soften_edges(image, {0, 0, 32, 16});
  EXPECT_EQ(image.pixels, before.pixels);
}

TEST(EdgeFilter, EdgesBlendSymmetricallyAndOnlyNearTheEdge) {
  Image image = square(40, 10, 30);
  soften_edges(image, {0, 0, 40, 40});
  // Pixels on both sides of the left edge move toward each other.
  const Rgb inside = image.at(10, 20), outside = image.at(9, 20);
  EXPECT_GT(inside.g, 40);
  EXPECT_LT(outside.g, 199);
  // Far from the edges nothing changes.
  EXPECT_EQ(image.at(20, 20).r, 200);
  EXPECT_EQ(image.at(2, 2).g, 199);
  // The square's mass (its green deficit) stays centred.
  double sum = 0, moment = 0;
  for (int x = 0; x < 40; ++x) {
    const double red = 199.0 - image.at(x, 20).g;
    sum += red;
    moment += red * (x + 0.5);
  }
  EXPECT_NEAR(moment / sum, 20.0, 1e-9);
}

TEST(EdgeFilter, EdgesOfEqualLuminanceAreLeftHard) {
  // A known limit of a luminance filter (FXAA's too): red on a grey of the
  // same luminance is not seen as an edge.
  Image image(20, 20);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) image.set(x, y, x < 10 ? Rgb{200, 40, 30} : Rgb{90, 90, 90});
  const Image before = image;
  soften_edges(image, {0, 0, 20, 20});
  EXPECT_EQ(image.pixels, before.pixels);
}

TEST(EdgeFilter, OnlyTheRegionIsTouched) {
  Image image = square(40, 10, 30);
  const Image before = image;
  soften_edges(image, {0, 0, 40, 15});
  for (int y = 16; y < 40; ++y)
    for (int x = 0; x < 40; ++x) EXPECT_EQ(image.at(x, y).r, before.at(x, y).r);
}

// A background of dots and a frame with a bar and a diagonal drawn over it.
Image dotted(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) image.set(x, y, (x % 7 == 3 && y % 5 == 2) ? Rgb{60, 60, 60} : Rgb{204, 204, 204});
  return image;
}

TEST(IncrementalEdgeFilter, GivesTheBytesOfTheWholeFilter) {
  const Viewport region{2, 1, 150, 60};
  const Image background = dotted(160, 70);
  IncrementalEdgeFilter filter;
  filter.set_background(background, region);
  for (int shift : {0, 13, 41, 97}) {
    Image frame = background;
    for (int y = 10; y < 30; ++y)
      for (int x = shift; x < shift + 25; ++x) frame.set(x, y, {30, 150, 60});
    for (int i = 0; i < 60; ++i) frame.set(shift / 2 + i, i, {150, 50, 190});
    frame.set(1, 1, {255, 0, 0});  // on the region's border: never filtered
    Image whole = frame;
    soften_edges(whole, region);
    Image out;
    filter.apply(frame, out, region);
    EXPECT_EQ(out.pixels, whole.pixels) << "shift " << shift;
  }
  // The background itself: the filtered background.
  Image whole = background, out;
  soften_edges(whole, region);
  filter.apply(background, out, region);
  EXPECT_EQ(out.pixels, whole.pixels);
  // Another region than the background's: filtered whole.
  const Viewport other{0, 0, 160, 70};
  whole = background;
  soften_edges(whole, other);
  filter.apply(background, out, other);
  EXPECT_EQ(out.pixels, whole.pixels);
}

TEST(OffscreenContext, IsACoreProfileOnMesa) {
  const OffscreenContext context(64, 32);
  EXPECT_GE(context.gl_version().front(), '3') << context.gl_version();
  EXPECT_NE(context.gl_version().find("Mesa"), std::string::npos) << context.gl_version();
  EXPECT_FALSE(context.renderer().empty());
}

TEST(OffscreenContext, RefusesImpossibleSizes) {
  EXPECT_THROW(OffscreenContext(0, 10), RenderError);
  EXPECT_THROW(OffscreenContext(20000, 10), RenderError);
}

}  // namespace
}  // namespace wiper::render

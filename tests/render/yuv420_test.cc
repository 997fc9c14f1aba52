// The encoder's colour conversion: BT.709 limited range, chroma the mean of
// each 2 x 2 block.

#include <gtest/gtest.h>

#include "render/yuv420.h"

namespace wiper::render {
namespace {

std::vector<std::uint8_t> planes_of(const Image& image) {
  std::vector<std::uint8_t> planes;
  rgb_to_yuv420(image, planes);
  return planes;
}

Image flat(Rgb c) {
  Image image(4, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) image.set(x, y, c);
  return image;
}

TEST(Yuv420, PrimariesAndGreysHaveTheirBt709Values) {
  struct Case {
    Rgb rgb;
    int y, cb, cr;
  };
  // BT.709 limited range: Y' = 16 + 219 (0.2126 R + 0.7152 G + 0.0722 B), to within one step.
  for (const Case& c : {Case{{0, 0, 0}, 16, 128, 128}, Case{{255, 255, 255}, 235, 128, 128},
                        Case{{128, 128, 128}, 126, 128, 128}, Case{{255, 0, 0}, 63, 102, 240},
                        Case{{0, 255, 0}, 173, 42, 26}, Case{{0, 0, 255}, 32, 240, 118}}) {
    const std::vector<std::uint8_t> p = planes_of(flat(c.rgb));
    ASSERT_EQ(p.size(), 8u + 2u + 2u);
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(p[static_cast<size_t>(i)], c.y, 1) << int(c.rgb.r) << "," << int(c.rgb.g) << "," << int(c.rgb.b);
    EXPECT_NEAR(p[8], c.cb, 1);
    EXPECT_NEAR(p[10], c.cr, 1);
    EXPECT_EQ(p[8], p[9]);
    EXPECT_EQ(p[10], p[11]);
  }
}

TEST(Yuv420, ChromaIsTheMeanOfItsBlock) {
  Image image = flat({128, 128, 128});
  image.set(0, 0, {255, 0, 0});  // one red pixel of the left block
  const std::vector<std::uint8_t> p = planes_of(image);
  EXPECT_GT(p[10], 128 + 20);  // the left block's Cr rises by about a quarter of red's 112
  EXPECT_LT(p[10], 128 + 30);
  EXPECT_EQ(p[11], 128);       // the right block is grey
}

}  // namespace
}  // namespace wiper::render

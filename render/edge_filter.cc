#include "render/edge_filter.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace wiper::render {

namespace {
// Luminance contrasts (0..255) below kFlat leave a pixel alone; from kFlat to
// kSharp the blend rises smoothly to its full half.
constexpr int kFlat = 10, kSharp = 64;
}  // namespace

void soften_edges(Image& image, const Viewport& region) {
  const int x0 = std::max(0, region.x), y0 = std::max(0, region.y);
  const int x1 = std::min(image.width, region.x + region.width), y1 = std::min(image.height, region.y + region.height);
  if (x1 - x0 < 3 || y1 - y0 < 3) return;
  const int w = image.width;
  // Luminance (Rec. 601 weights in 8-bit fixed point) of the region, and the
  // original pixels to read from while writing.
  std::vector<std::uint8_t> luma(static_cast<size_t>(w) * static_cast<size_t>(y1 - y0));
  const std::vector<std::uint8_t> source(image.pixels.begin() + static_cast<std::ptrdiff_t>(y0) * w * 3,
                                         image.pixels.begin() + static_cast<std::ptrdiff_t>(y1) * w * 3);
  for (size_t i = 0; i < luma.size(); ++i) {
    const std::uint8_t* p = &source[i * 3];
    luma[i] = static_cast<std::uint8_t>((77 * p[0] + 150 * p[1] + 29 * p[2]) >> 8);
  }
  const auto at = [&](int x, int y) { return static_cast<size_t>(y - y0) * static_cast<size_t>(w) + static_cast<size_t>(x); };
  for (int y = y0 + 1; y < y1 - 1; ++y)
    for (int x = x0 + 1; x < x1 - 1; ++x) {
      const int c = luma[at(x, y)], n = luma[at(x, y - 1)], s = luma[at(x, y + 1)], e = luma[at(x + 1, y)],
                wv = luma[at(x - 1, y)];
      const int contrast = std::max({c, n, s, e, wv}) - std::min({c, n, s, e, wv});
      if (contrast < kFlat) continue;
      // The gradient's larger component says whether the edge runs more
      // horizontally (blend with the pixels above and below) or vertically.
      const bool horizontal_edge = std::abs(n - s) >= std::abs(e - wv);
      const size_t a = horizontal_edge ? at(x, y - 1) : at(x - 1, y);
      const size_t b = horizontal_edge ? at(x, y + 1) : at(x + 1, y);
      // smoothstep(kFlat, kSharp, contrast) in 1/256ths, halved.
      const int t = std::min(256, (contrast - kFlat) * 256 / (kSharp - kFlat));
      const int amount = (t * t * (768 - 2 * t)) >> 17;  // 0..128
      std::uint8_t* out = &image.pixels[(static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)) * 3];
      const std::uint8_t* centre = &source[at(x, y) * 3];
      for (int k = 0; k < 3; ++k) {
        const int across = (source[a * 3 + static_cast<size_t>(k)] + source[b * 3 + static_cast<size_t>(k)] + 1) / 2;
        out[k] = static_cast<std::uint8_t>(centre[k] + (((across - centre[k]) * amount) >> 8));
      }
    }
}

}  // namespace wiper::render

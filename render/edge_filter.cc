#include "render/edge_filter.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace wiper::render {

namespace {

// Luminance contrasts (0..255) below kFlat leave a pixel alone; from kFlat to
// kSharp the blend rises smoothly to its full half.
constexpr int kFlat = 10, kSharp = 64;
// The incremental filter compares frames with the background in blocks of
// this many pixels of a row.
constexpr int kBlock = 32;

// Luminance, Rec. 601 weights in 8-bit fixed point.
inline std::uint8_t luma_of(const std::uint8_t* p) {
  return static_cast<std::uint8_t>((77 * p[0] + 150 * p[1] + 29 * p[2]) >> 8);
}

void fill_luma(const Image& image, int y, int a, int b, std::uint8_t* luma) {
  const std::uint8_t* row = &image.pixels[static_cast<size_t>(y) * static_cast<size_t>(image.width) * 3];
  for (int x = a; x <= b; ++x) luma[x] = luma_of(row + static_cast<size_t>(x) * 3);
}

// The filter for pixels a..b of row y (interior pixels: each has four
// neighbours), reading `source` and its luminance rows `up`, `here`, `down`
// (indexed by x), writing `out`, which may not be `source`.
void filter_span(const Image& source, Image& out, const std::uint8_t* up, const std::uint8_t* here,
                 const std::uint8_t* down, int y, int a, int b) {
  const size_t stride = static_cast<size_t>(source.width) * 3;
  const std::uint8_t* row = &source.pixels[static_cast<size_t>(y) * stride];
  std::uint8_t* out_row = &out.pixels[static_cast<size_t>(y) * stride];
  for (int x = a; x <= b; ++x) {
    const int c = here[x], n = up[x], s = down[x], e = here[x + 1], wv = here[x - 1];
    const size_t at = static_cast<size_t>(x) * 3;
    const std::uint8_t* centre = row + at;
    std::uint8_t* result = out_row + at;
    const int contrast = std::max({c, n, s, e, wv}) - std::min({c, n, s, e, wv});
    if (contrast < kFlat) {
      std::memcpy(result, centre, 3);
      continue;
    }
    // The gradient's larger component says whether the edge runs more
    // horizontally (blend with the pixels above and below) or vertically.
    const bool horizontal_edge = std::abs(n - s) >= std::abs(e - wv);
    const std::uint8_t* first = horizontal_edge ? centre - stride : centre - 3;
    const std::uint8_t* second = horizontal_edge ? centre + stride : centre + 3;
    // smoothstep(kFlat, kSharp, contrast) in 1/256ths, halved.
    const int t = std::min(256, (contrast - kFlat) * 256 / (kSharp - kFlat));
    const int amount = (t * t * (768 - 2 * t)) >> 17;  // 0..128
    for (int k = 0; k < 3; ++k) {
      const int across = (first[k] + second[k] + 1) / 2;
      result[k] = static_cast<std::uint8_t>(centre[k] + (((across - centre[k]) * amount) >> 8));
    }
  }
}

struct Bounds {
  int x0, y0, x1, y1;  // the region clipped to the image, half-open
  bool too_small() const { return x1 - x0 < 3 || y1 - y0 < 3; }
};

Bounds clip(const Image& image, const Viewport& region) {
  return {std::max(0, region.x), std::max(0, region.y), std::min(image.width, region.x + region.width),
          std::min(image.height, region.y + region.height)};
}

bool same_viewport(const Viewport& a, const Viewport& b) {
  return a.x == b.x && a.y == b.y && a.width == b.width && a.height == b.height;
}

}  // namespace

void soften_edges(Image& image, const Viewport& region) {
  const Bounds r = clip(image, region);
  if (r.too_small()) return;
  const auto w = static_cast<size_t>(image.width);
  std::vector<std::uint8_t> luma(w * static_cast<size_t>(image.height));
  for (int y = r.y0; y < r.y1; ++y) fill_luma(image, y, r.x0, r.x1 - 1, &luma[static_cast<size_t>(y) * w]);
  const Image source = image;
  for (int y = r.y0 + 1; y < r.y1 - 1; ++y) {
    const std::uint8_t* here = &luma[static_cast<size_t>(y) * w];
    filter_span(source, image, here - w, here, here + w, y, r.x0 + 1, r.x1 - 2);
  }
}

void IncrementalEdgeFilter::set_background(const Image& background, const Viewport& region) {
  background_ = background;
  filtered_ = background;
  soften_edges(filtered_, region);
  region_ = region;
}

void IncrementalEdgeFilter::apply(const Image& frame, Image& out, const Viewport& region) {
  if (!has_background() || frame.width != background_.width || frame.height != background_.height ||
      !same_viewport(region, region_)) {
    out = frame;
    soften_edges(out, region);
    return;
  }
  const int w = frame.width, h = frame.height, blocks = (w + kBlock - 1) / kBlock;
  const size_t stride = static_cast<size_t>(w) * 3;
  out.width = w;
  out.height = h;
  out.pixels = filtered_.pixels;  // right wherever the frame is the background around a pixel
  // Which blocks of each row differ from the background; those pixels are
  // copied as drawn (the filter below then blends the ones it touches).
  dirty_.assign(static_cast<size_t>(h) * static_cast<size_t>(blocks), 0);
  for (int y = 0; y < h; ++y) {
    const size_t row = static_cast<size_t>(y) * stride;
    if (std::memcmp(&frame.pixels[row], &background_.pixels[row], stride) == 0) continue;
    for (int b = 0; b < blocks; ++b) {
      const size_t from = row + static_cast<size_t>(b) * kBlock * 3;
      const size_t bytes = static_cast<size_t>(std::min(kBlock, w - b * kBlock)) * 3;
      if (std::memcmp(&frame.pixels[from], &background_.pixels[from], bytes) == 0) continue;
      dirty_[static_cast<size_t>(y) * static_cast<size_t>(blocks) + static_cast<size_t>(b)] = 1;
      std::memcpy(&out.pixels[from], &frame.pixels[from], bytes);
    }
  }
  const Bounds r = clip(frame, region);
  if (r.too_small()) return;
  luma_.resize(3 * static_cast<size_t>(w));
  std::uint8_t* up = &luma_[0];
  std::uint8_t* here = &luma_[static_cast<size_t>(w)];
  std::uint8_t* down = &luma_[2 * static_cast<size_t>(w)];
  const auto is_dirty = [&](int y, int b) {
    return dirty_[static_cast<size_t>(y) * static_cast<size_t>(blocks) + static_cast<size_t>(b)] != 0;
  };
  for (int y = r.y0 + 1; y < r.y1 - 1; ++y)
    for (int b = 0; b < blocks;) {
      // A run of blocks where this row or the rows above and below it differ.
      const auto needed = [&](int block) {
        return is_dirty(y - 1, block) || is_dirty(y, block) || is_dirty(y + 1, block);
      };
      if (!needed(b)) {
        ++b;
        continue;
      }
      int end = b;
      while (end + 1 < blocks && needed(end + 1)) ++end;
      // One pixel either side: the neighbours of a changed pixel change too.
      const int a = std::max(r.x0 + 1, b * kBlock - 1), z = std::min(r.x1 - 2, (end + 1) * kBlock);
      if (a <= z) {
        fill_luma(frame, y - 1, a, z, up);
        fill_luma(frame, y, a - 1, z + 1, here);
        fill_luma(frame, y + 1, a, z, down);
        filter_span(frame, out, up, here, down, y, a, z);
      }
      b = end + 1;
    }
}

}  // namespace wiper::render

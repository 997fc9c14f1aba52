#include "render/yuv420.h"

namespace wiper::render {

namespace {
// BT.709 (Kr 0.2126, Kb 0.0722) scaled to limited range, in 1/256ths; each
// chroma row sums to zero, so a grey has Cb = Cr = 128 exactly.
constexpr int kYr = 47, kYg = 157, kYb = 16;
constexpr int kUr = -26, kUg = -86, kUb = 112;
constexpr int kVr = 112, kVg = -102, kVb = -10;
}  // namespace

void rgb_to_yuv420(const Image& image, std::vector<std::uint8_t>& planes) {
  const int w = image.width, h = image.height;
  const size_t luma = static_cast<size_t>(w) * static_cast<size_t>(h);
  const size_t chroma = luma / 4;
  planes.resize(luma + 2 * chroma);
  std::uint8_t* y_plane = planes.data();
  std::uint8_t* u_plane = y_plane + luma;
  std::uint8_t* v_plane = u_plane + chroma;
  const std::uint8_t* rgb = image.pixels.data();
  const size_t stride = static_cast<size_t>(w) * 3;
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* row = rgb + static_cast<size_t>(y) * stride;
    std::uint8_t* out = y_plane + static_cast<size_t>(y) * static_cast<size_t>(w);
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* p = row + 3 * static_cast<size_t>(x);
      out[x] = static_cast<std::uint8_t>(16 + ((kYr * p[0] + kYg * p[1] + kYb * p[2] + 128) >> 8));
    }
  }
  for (int y = 0; y < h / 2; ++y) {
    const std::uint8_t* top = rgb + static_cast<size_t>(2 * y) * stride;
    const std::uint8_t* bottom = top + stride;
    std::uint8_t* u = u_plane + static_cast<size_t>(y) * static_cast<size_t>(w / 2);
    std::uint8_t* v = v_plane + static_cast<size_t>(y) * static_cast<size_t>(w / 2);
    for (int x = 0; x < w / 2; ++x) {
      const size_t at = 6 * static_cast<size_t>(x);
      // Sums of the block's four pixels (0..1020), then 1/256ths of a quarter.
      const int r = top[at] + top[at + 3] + bottom[at] + bottom[at + 3];
      const int g = top[at + 1] + top[at + 4] + bottom[at + 1] + bottom[at + 4];
      const int b = top[at + 2] + top[at + 5] + bottom[at + 2] + bottom[at + 5];
      u[x] = static_cast<std::uint8_t>(128 + ((kUr * r + kUg * g + kUb * b + 512) >> 10));
      v[x] = static_cast<std::uint8_t>(128 + ((kVr * r + kVg * g + kVb * b + 512) >> 10));
    }
  }
}

}  // namespace wiper::render

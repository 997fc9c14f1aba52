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
  const size_t stride = static_cast<size_t>(w) * 3;
  const auto luma_of = [](const std::uint8_t* p) {
    return static_cast<std::uint8_t>(16 + ((kYr * p[0] + kYg * p[1] + kYb * p[2] + 128) >> 8));
  };
  // One pass over each pair of rows: the four luma samples of a 2 x 2 block
  // and its chroma from the same loads.
  for (int y = 0; y < h / 2; ++y) {
    const std::uint8_t* top = image.pixels.data() + static_cast<size_t>(2 * y) * stride;
    const std::uint8_t* bottom = top + stride;
    std::uint8_t* y_top = y_plane + static_cast<size_t>(2 * y) * static_cast<size_t>(w);
    std::uint8_t* y_bottom = y_top + w;
    std::uint8_t* u = u_plane + static_cast<size_t>(y) * static_cast<size_t>(w / 2);
    std::uint8_t* v = v_plane + static_cast<size_t>(y) * static_cast<size_t>(w / 2);
    for (int x = 0; x < w / 2; ++x) {
      const std::uint8_t* a = top + 6 * static_cast<size_t>(x);
      const std::uint8_t* b = bottom + 6 * static_cast<size_t>(x);
      y_top[2 * x] = luma_of(a);
      y_top[2 * x + 1] = luma_of(a + 3);
      y_bottom[2 * x] = luma_of(b);
      y_bottom[2 * x + 1] = luma_of(b + 3);
      // Sums of the block's four pixels (0..1020), then 1/256ths of a quarter.
      const int r = a[0] + a[3] + b[0] + b[3];
      const int g = a[1] + a[4] + b[1] + b[4];
      const int bl = a[2] + a[5] + b[2] + b[5];
      u[x] = static_cast<std::uint8_t>(128 + ((kUr * r + kUg * g + kUb * bl + 512) >> 10));
      v[x] = static_cast<std::uint8_t>(128 + ((kVr * r + kVg * g + kVb * bl + 512) >> 10));
    }
  }
}

}  // namespace wiper::render

#pragma once
// An RGB image, 8 bits per channel, rows top-down (row 0 is the top of the
// picture), as PNG files expect them.

#include <cstdint>
#include <cstring>
#include <vector>

namespace wiper::render {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 3

  Image() = default;
  Image(int w, int h) : width(w), height(h), pixels(static_cast<size_t>(w) * static_cast<size_t>(h) * 3, 0) {}
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  Rgb at(int x, int y) const {
    const std::uint8_t* p = &pixels[offset(x, y)];
    return {p[0], p[1], p[2]};
  }
  // Fills the rectangle (clipped to the image) with `c`.
  void fill(int x0, int y0, int w, int h, Rgb c) {
    const int xa = x0 < 0 ? 0 : x0, xb = x0 + w > width ? width : x0 + w;
    const int ya = y0 < 0 ? 0 : y0, yb = y0 + h > height ? height : y0 + h;
    if (xa >= xb || ya >= yb) return;
    for (int x = xa; x < xb; ++x) set(x, ya, c);
    const size_t bytes = static_cast<size_t>(xb - xa) * 3;
    for (int y = ya + 1; y < yb; ++y) std::memcpy(&pixels[offset(xa, y)], &pixels[offset(xa, ya)], bytes);
  }
  void set(int x, int y, Rgb c) {
    if (!contains(x, y)) return;
    std::uint8_t* p = &pixels[offset(x, y)];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  }

 private:
  size_t offset(int x, int y) const {
    return (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 3;
  }
};

}  // namespace wiper::render

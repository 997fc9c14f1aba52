#pragma once
// What is drawn over the 3D picture, in a band along the bottom of the frame
// (the picture itself stays uncovered):
//   - a text line: time, the number of the last true impact and its arm, the
//     last flight time (between the last two true impacts) and, with a
//     reference, the flight time the reference asked for it;
//   - the reference pattern: a chart of the flight ending at each impact,
//     true flights as red squares up to now, the reference flight times as
//     white ticks (including the ones still ahead), the current impact marked.
// Drawn on the CPU into the read-back frame, with bitmap_font.h.

#include <vector>

#include "render/camera.h"
#include "render/image.h"
#include "render/recording.h"

namespace wiper::render {

// The split of a width x height frame: the scene's viewport above, the band below.
struct FrameLayout {
  Viewport scene;
  Viewport band;
};
FrameLayout frame_layout(int width, int height);

// The text line of the frame at time t (also what tests read).
std::string overlay_text(const Recording& recording, double t_s);

class OverlayPainter {
 public:
  explicit OverlayPainter(const Recording& recording);
  void draw(Image& image, const FrameLayout& layout, double t_s) const;

 private:
  const Recording& recording_;
  std::vector<double> flight_to_;  // [k - 1]: t_k - t_{k-1}, NaN for k = 1
  double low_s_ = 0, high_s_ = 1;     // the chart's fixed range
};

}  // namespace wiper::render

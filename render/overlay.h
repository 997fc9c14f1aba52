#pragma once
// What is drawn over the 3D picture, in a band along the bottom of the frame
// (the picture itself stays uncovered):
//   - a text line: time, the number of the last true impact and its arm, the
//     last flight time (between the last two true impacts) and, with a
//     reference, the flight time the reference asked for it;
//   - the flight chart: the flight ending at each impact k (k on the
//     horizontal axis, numbered), in seconds on the vertical axis (ticks and
//     labels), true flights as red squares up to now, the reference flight
//     times as white ticks (including the ones still ahead), the current
//     impact marked by a yellow line;
//   - the legend (legend.h): what each colour of the picture and of the chart is.
// Drawn on the CPU into the read-back frame, with bitmap_font.h.

#include <string>
#include <vector>

#include "render/camera.h"
#include "render/image.h"
#include "render/legend.h"
#include "render/recording.h"

namespace wiper::render {

// The split of a width x height frame: the scene's viewport above, the band
// below (a quarter of the height), and the band's text scale (font pixels per
// glyph pixel: 2 at 720 lines).
struct FrameLayout {
  Viewport scene;
  Viewport band;
  int text_scale = 1;
};
FrameLayout frame_layout(int width, int height);

// The text line of the frame at time t (also what tests read).
std::string overlay_text(const Recording& recording, double t_s);

// The flight chart's vertical ticks: "nice" values (1, 2 or 5 times a power
// of ten apart) inside [low_s, high_s], two to five of them; and a tick's
// label, with as many decimals as the spacing needs ("0.90").
std::vector<double> flight_ticks(double low_s, double high_s);
std::string tick_label(double value_s, double spacing_s);

// Where the band's parts are, for a frame layout (tests look at them).
struct BandLayout {
  Viewport text;     // the text line
  Viewport chart;    // the chart's plot area (axes along its left and bottom)
  Viewport content;  // below the text line: chart, labels and legend
  std::vector<PlacedLegendEntry> legend;
};

class OverlayPainter {
 public:
  explicit OverlayPainter(const Recording& recording);
  void draw(Image& image, const FrameLayout& layout, double t_s) const;
  BandLayout band_layout(const FrameLayout& layout) const;
  // The chart's fixed vertical range [s]: the whole recording's flights and
  // reference flights, padded, so it never rescales while the video plays.
  double low_s() const { return low_s_; }
  double high_s() const { return high_s_; }

 private:
  const Recording& recording_;
  std::vector<LegendEntry> legend_;
  std::vector<double> flight_to_;  // [k - 1]: t_k - t_{k-1}, NaN for k = 1
  double low_s_ = 0, high_s_ = 1;     // the chart's fixed range
};

}  // namespace wiper::render

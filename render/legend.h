#pragma once
// The key to the picture's colours, drawn in the overlay band beside the
// flight chart (overlay.h), so that a video explains itself: the red puck
// (the simulated truth), the blue ghost (the analytic model of
// recording.json's `ghost`, driven by the same commands), the green right arm
// and the purple left arm, the white of an impact's flash; and the chart's own
// marks (measured flights, reference flights, the current impact).

#include <string>
#include <vector>

#include "render/camera.h"
#include "render/image.h"
#include "render/recording.h"

namespace wiper::render {

struct LegendEntry {
  enum class Swatch { kDisc, kBar, kSquare, kTick };
  Swatch swatch = Swatch::kBar;
  Rgb colour;        // as the object appears in the frame
  std::string text;  // what it is
};

// The entries for a recording: no ghost entry without a ghost drawn in some
// frame, one arm for the ball, no reference entry without a reference.
std::vector<LegendEntry> legend_entries(const Recording& recording);

// Where an entry goes: its swatch and its text's top-left corner.
struct PlacedLegendEntry {
  LegendEntry entry;
  Viewport swatch;
  int text_x = 0, text_y = 0;
};

// Lays the entries out in a column at the right of `area` (the band below the
// text line), each line `scale` font pixels high; empty when they do not fit.
// `left` receives the x where the column starts (area's right end when empty).
std::vector<PlacedLegendEntry> place_legend(const std::vector<LegendEntry>& entries, const Viewport& area,
                                            int scale, int& left);

void draw_legend(Image& image, const std::vector<PlacedLegendEntry>& legend, int scale);

}  // namespace wiper::render

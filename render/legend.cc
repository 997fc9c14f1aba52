#include "render/legend.h"

#include <algorithm>

#include "render/bitmap_font.h"
#include "render/palette.h"

namespace wiper::render {

std::vector<LegendEntry> legend_entries(const Recording& recording) {
  using Swatch = LegendEntry::Swatch;
  const RecordingMeta& meta = recording.meta;
  const bool ball = meta.plant == PlantShape::kBall;
  std::vector<LegendEntry> entries;
  entries.push_back({Swatch::kDisc, to_rgb(palette::kPuck), ball ? "ball (simulated)" : "puck (simulated)"});
  const bool ghost_drawn = std::any_of(recording.frames.begin(), recording.frames.end(),
                                       [](const Frame& f) { return f.has_ghost(); });
  if (meta.ghost != "none" && ghost_drawn) {
    // The ghost is translucent: it shows blended over the table.
    const Rgb ghost = to_rgb(over(palette::kGhost, palette::kTable, palette::kGhost.a));
    entries.push_back({Swatch::kDisc, ghost,
                       meta.ghost == "exact-planar" ? "ghost: exact planar model, same commands"
                                                    : "ghost: " + meta.ghost + " model, same commands"});
  }
  const char* arm = meta.plant == PlantShape::kSquareWedge ? " edge" : " arm";
  entries.push_back(
      {Swatch::kBar, to_rgb(palette::kRightArm), ball ? std::string("paddle") : std::string("right") + arm});
  if (!ball) entries.push_back({Swatch::kBar, to_rgb(palette::kLeftArm), std::string("left") + arm});
  entries.push_back({Swatch::kBar, to_rgb(over(palette::kFlash, palette::kRightArm, palette::kFlashMix)),
                     std::string("just hit: an impact")});
  entries.push_back({Swatch::kSquare, palette::kFlightDot, "measured flight (chart)"});
  if (!recording.reference_flight_s.empty())
    entries.push_back({Swatch::kTick, palette::kReferenceTick, "reference flight (chart)"});
  return entries;
}

std::vector<PlacedLegendEntry> place_legend(const std::vector<LegendEntry>& entries, const Viewport& area, int scale,
                                            int& left) {
  left = area.x + area.width;
  const int pitch = kCellHeight * scale + 1, swatch_width = 3 * kCellWidth * scale;
  int widest = 0;
  for (const LegendEntry& e : entries) widest = std::max(widest, text_width(e.text, scale));
  const int width = swatch_width + widest;
  const int height = static_cast<int>(entries.size()) * pitch;
  if (entries.empty() || height > area.height || width > area.width / 2) return {};
  left = area.x + area.width - width;
  std::vector<PlacedLegendEntry> placed;
  int y = area.y + (area.height - height) / 2;
  for (const LegendEntry& e : entries) {
    // The swatch centred on the glyphs' x-height, two cells wide.
    const int glyph = kGlyphHeight * scale - scale;
    Viewport swatch{left, y, 2 * kCellWidth * scale, glyph};
    switch (e.swatch) {
      case LegendEntry::Swatch::kDisc:
      case LegendEntry::Swatch::kSquare:
        swatch = {left + kCellWidth * scale / 2, y, glyph, glyph};
        break;
      case LegendEntry::Swatch::kBar:
        swatch = {left, y + glyph / 4, 2 * kCellWidth * scale, std::max(2, glyph / 2)};
        break;
      case LegendEntry::Swatch::kTick:
        swatch = {left, y + glyph / 2 - scale / 2, 2 * kCellWidth * scale, std::max(1, scale)};
        break;
    }
    placed.push_back({e, swatch, left + swatch_width, y});
    y += pitch;
  }
  return placed;
}

void draw_legend(Image& image, const std::vector<PlacedLegendEntry>& legend, int scale) {
  for (const PlacedLegendEntry& p : legend) {
    const Viewport& s = p.swatch;
    if (p.entry.swatch == LegendEntry::Swatch::kDisc) {
      // A filled circle in the square.
      const double r = s.width / 2.0, cx = s.x + r, cy = s.y + r;
      for (int y = s.y; y < s.y + s.height; ++y)
        for (int x = s.x; x < s.x + s.width; ++x)
          if ((x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy) <= r * r)
            image.set(x, y, p.entry.colour);
    } else {
      image.fill(s.x, s.y, s.width, s.height, p.entry.colour);
    }
    draw_text(image, p.text_x, p.text_y, p.entry.text, palette::kText, scale);
  }
}

}  // namespace wiper::render

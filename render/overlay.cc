#include "render/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/bitmap_font.h"

namespace wiper::render {

namespace {

constexpr Rgb kBand{24, 26, 30};
constexpr Rgb kText{235, 235, 235};
constexpr Rgb kAxis{110, 112, 118};
constexpr Rgb kFlightDot{230, 60, 50};
constexpr Rgb kReferenceTick{245, 245, 245};
constexpr Rgb kNow{250, 210, 40};
constexpr int kChartImpacts = 40;

void fill(Image& image, int x0, int y0, int w, int h, Rgb c) {
  for (int y = std::max(0, y0); y < std::min(image.height, y0 + h); ++y)
    for (int x = std::max(0, x0); x < std::min(image.width, x0 + w); ++x) image.set(x, y, c);
}

// The number of true impacts at or before t.
size_t impacts_until(const Recording& r, double t_s) {
  return static_cast<size_t>(std::upper_bound(r.impacts.begin(), r.impacts.end(), t_s,
                                              [](double t, const RecordedImpact& i) { return t < i.t_s; }) -
                             r.impacts.begin());
}

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

}  // namespace

FrameLayout frame_layout(int width, int height) {
  const int band = std::clamp(height / 5, std::min(48, height / 2), height / 2);
  return {{0, 0, width, height - band}, {0, height - band, width, band}};
}

std::string overlay_text(const Recording& r, double t_s) {
  const size_t n = impacts_until(r, t_s);
  std::string line = "t = " + format("%.3f", t_s) + " s";
  if (n == 0) return line.append("   no impact yet");
  const RecordedImpact& last = r.impacts[n - 1];
  line.append("   impact ").append(std::to_string(last.k)).append(r.meta.plant == PlantShape::kBall ? "" :
                                                                  last.arm == 0 ? " (right)" : " (left)");
  line.append("   last flight ");
  line.append(n >= 2 ? format("%.4f", last.t_s - r.impacts[n - 2].t_s) + " s" : std::string("-"));
  const auto k = static_cast<size_t>(last.k);
  if (k <= r.reference_flight_s.size() && std::isfinite(r.reference_flight_s[k - 1]))
    line.append(" (reference ").append(format("%.4f", r.reference_flight_s[k - 1])).append(" s)");
  return line;
}

OverlayPainter::OverlayPainter(const Recording& recording) : recording_(recording) {
  std::vector<double> all;
  for (size_t i = 0; i < recording.impacts.size(); ++i) {
    flight_to_.push_back(i == 0 ? NAN : recording.impacts[i].t_s - recording.impacts[i - 1].t_s);
    if (i > 0) all.push_back(flight_to_.back());
  }
  for (double f : recording.reference_flight_s)
    if (std::isfinite(f)) all.push_back(f);
  if (!all.empty()) {
    // The range of the whole recording, so the chart never rescales while it plays.
    const auto [lo, hi] = std::minmax_element(all.begin(), all.end());
    const double pad = std::max(0.1 * (*hi - *lo), 0.05 * *hi + 1e-6);
    low_s_ = std::max(0.0, *lo - pad);
    high_s_ = *hi + pad;
  }
}

void OverlayPainter::draw(Image& image, const FrameLayout& layout, double t_s) const {
  const Viewport& band = layout.band;
  fill(image, band.x, band.y, band.width, band.height, kBand);
  const int scale = std::max(1, band.height / 60);
  draw_text(image, band.x + 8 * scale, band.y + 6 * scale, overlay_text(recording_, t_s), kText, scale);

  // The chart: below the text line, across the band.
  const int x0 = band.x + 8 * scale, x1 = band.x + band.width - 8 * scale;
  const int y0 = band.y + 6 * scale + kCellHeight * scale + 4 * scale, y1 = band.y + band.height - 4 * scale;
  if (y1 - y0 < 8 || x1 - x0 < 40) return;
  fill(image, x0, y1, x1 - x0, 1, kAxis);
  fill(image, x0, y0, 1, y1 - y0, kAxis);
  const size_t now = impacts_until(recording_, t_s);  // impacts 1..now have happened
  // Impacts shown: the last kChartImpacts up to a few ahead of now (the pattern to come).
  const int ahead = kChartImpacts / 8;
  const int last = static_cast<int>(now) + ahead;
  const int first = std::max(1, last - kChartImpacts + 1);
  const double step = static_cast<double>(x1 - x0 - 4) / kChartImpacts;
  const auto x_of = [&](int k) { return x0 + 2 + static_cast<int>(std::lround((k - first + 0.5) * step)); };
  const auto y_of = [&](double f) {
    return y1 - 1 - static_cast<int>(std::lround((f - low_s_) / (high_s_ - low_s_) * (y1 - y0 - 2)));
  };
  const int half = std::max(1, static_cast<int>(step / 3));
  for (int k = first; k <= last; ++k) {
    const auto i = static_cast<size_t>(k - 1);
    if (i < recording_.reference_flight_s.size() && std::isfinite(recording_.reference_flight_s[i]))
      fill(image, x_of(k) - half, y_of(recording_.reference_flight_s[i]), 2 * half + 1, std::max(1, scale), kReferenceTick);
    // The flight ending at impact k is known once impact k has happened.
    if (i < flight_to_.size() && static_cast<size_t>(k) <= now && std::isfinite(flight_to_[i]))
      fill(image, x_of(k) - scale - 1, y_of(flight_to_[i]) - scale - 1, 2 * scale + 3, 2 * scale + 3, kFlightDot);
  }
  if (now >= 1) fill(image, x_of(static_cast<int>(now)), y0, 1, y1 - y0, kNow);
}

}  // namespace wiper::render

#include "render/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/bitmap_font.h"
#include "render/palette.h"

namespace wiper::render {

namespace {

constexpr int kChartImpacts = 40;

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

// The smallest of 1, 2, 5 times a power of ten that is at least `raw`.
double nice_step(double raw) {
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * power >= raw * (1 - 1e-9)) return m * power;
  return 10 * power;
}

}  // namespace

FrameLayout frame_layout(int width, int height) {
  const int band = std::clamp(height / 4, std::min(48, height / 2), height / 2);
  return {{0, 0, width, height - band}, {0, height - band, width, band}, std::max(1, height / 360)};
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

std::vector<double> flight_ticks(double low_s, double high_s) {
  std::vector<double> ticks;
  if (!(high_s > low_s)) return ticks;
  for (double step = nice_step((high_s - low_s) / 4);; step = nice_step(step * 1.5)) {
    ticks.clear();
    for (double v = std::ceil(low_s / step - 1e-9) * step; v <= high_s * (1 + 1e-12); v += step)
      ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
    if (ticks.size() <= 5) return ticks;
  }
}

std::string tick_label(double value_s, double spacing_s) {
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(spacing_s) - 1e-9)), 0, 6);
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value_s);
  return buffer;
}

OverlayPainter::OverlayPainter(const Recording& recording)
    : recording_(recording), legend_(legend_entries(recording)) {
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

BandLayout OverlayPainter::band_layout(const FrameLayout& layout) const {
  const Viewport& band = layout.band;
  const int s = layout.text_scale, line = kCellHeight * s;
  BandLayout b;
  b.text = {band.x + 8 * s, band.y + 6 * s, band.width - 16 * s, line};
  const int top = b.text.y + line + 4 * s;
  b.content = {band.x + 8 * s, top, band.width - 16 * s, band.y + band.height - 4 * s - top};
  int legend_left = 0;
  b.legend = place_legend(legend_, b.content, s, legend_left);
  // The chart: a title line above it, its tick labels left of it and below it.
  const int labels = text_width(tick_label(high_s_, 0.001), s) + 3 * s;
  const int right = (b.legend.empty() ? b.content.x + b.content.width : legend_left - 8 * kCellWidth * s / 3);
  b.chart = {b.content.x + labels, top + line + 2 * s, right - b.content.x - labels, 0};
  b.chart.height = b.content.y + b.content.height - (line + 2 * s) - b.chart.y;
  return b;
}

void OverlayPainter::draw(Image& image, const FrameLayout& layout, double t_s) const {
  const Viewport& band = layout.band;
  image.fill(band.x, band.y, band.width, band.height, palette::kBand);
  const int s = layout.text_scale;
  const BandLayout b = band_layout(layout);
  draw_text(image, b.text.x, b.text.y, overlay_text(recording_, t_s), palette::kText, s);
  draw_legend(image, b.legend, s);

  const Viewport& c = b.chart;
  if (c.height < 8 || c.width < 40) return;
  const int x0 = c.x, x1 = c.x + c.width, y0 = c.y, y1 = c.y + c.height;
  draw_text(image, b.content.x, b.content.y, "flight before impact k [s], yellow: now", palette::kText, s);
  const auto y_of = [&](double f) {
    return y1 - 1 - static_cast<int>(std::lround((f - low_s_) / (high_s_ - low_s_) * (y1 - y0 - 2)));
  };
  // The vertical axis: grid lines and labels at the ticks.
  const std::vector<double> ticks = flight_ticks(low_s_, high_s_);
  const double spacing = ticks.size() >= 2 ? ticks[1] - ticks[0] : high_s_ - low_s_;
  for (double v : ticks) {
    const int y = y_of(v);
    image.fill(x0, y, x1 - x0, 1, palette::kGrid);
    image.fill(x0 - 2 * s, y, 2 * s, 1, palette::kAxis);
    const std::string label = tick_label(v, spacing);
    draw_text(image, x0 - 3 * s - text_width(label, s), y - (kGlyphHeight - 1) * s / 2, label, palette::kText, s);
  }
  image.fill(x0, y1, x1 - x0, 1, palette::kAxis);
  image.fill(x0, y0, 1, y1 - y0, palette::kAxis);

  const size_t now = impacts_until(recording_, t_s);  // impacts 1..now have happened
  // Impacts shown: the last kChartImpacts up to a few ahead of now (the pattern to come).
  const int ahead = kChartImpacts / 8;
  const int last = static_cast<int>(now) + ahead;
  const int first = std::max(1, last - kChartImpacts + 1);
  const double step = static_cast<double>(x1 - x0 - 4) / kChartImpacts;
  const auto x_of = [&](int k) { return x0 + 2 + static_cast<int>(std::lround((k - first + 0.5) * step)); };
  // The horizontal axis: impact numbers every 5, 10, 20, ... impacts, as fits.
  int every = 5;
  while (every * step < text_width("0000", s) + 4 * s) every *= 2;
  const std::string axis_title = "impact k";
  const int title_x = x1 - text_width(axis_title, s);
  draw_text(image, title_x, y1 + 2 * s, axis_title, palette::kText, s);
  for (int k = (first + every - 1) / every * every; k <= first + kChartImpacts - 1; k += every) {
    const std::string label = std::to_string(k);
    const int x = x_of(k), w = text_width(label, s);
    image.fill(x, y1 + 1, 1, 2 * s, palette::kAxis);
    if (x + w / 2 < title_x - 2 * s) draw_text(image, x - w / 2, y1 + 2 * s, label, palette::kText, s);
  }

  const int half = std::max(1, static_cast<int>(step / 3));
  for (int k = first; k <= last; ++k) {
    const auto i = static_cast<size_t>(k - 1);
    if (i < recording_.reference_flight_s.size() && std::isfinite(recording_.reference_flight_s[i]))
      image.fill(x_of(k) - half, y_of(recording_.reference_flight_s[i]), 2 * half + 1, std::max(1, s),
                 palette::kReferenceTick);
    // The flight ending at impact k is known once impact k has happened.
    if (i < flight_to_.size() && static_cast<size_t>(k) <= now && std::isfinite(flight_to_[i]))
      image.fill(x_of(k) - s - 1, y_of(flight_to_[i]) - s - 1, 2 * s + 3, 2 * s + 3, palette::kFlightDot);
  }
  if (now >= 1) image.fill(x_of(static_cast<int>(now)), y0, 1, y1 - y0, palette::kNow);
}

}  // namespace wiper::render

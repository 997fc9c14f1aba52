#include "html_report/sweep_map.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <vector>

#include "html_report/csv_file.h"
#include "html_report/html.h"
#include "html_report/input_error.h"

namespace wiper::html_report {

namespace fs = std::filesystem;

namespace {

struct Cell {
  long index = 0;
  double x = 0, y = 0;
  std::string simulated, exists, stable, agrees;
  double radius = NAN;
};

// The colours of analysis/sweep/stability_map.cc's plot, one per class.
const char* colour_of(const std::string& simulated) {
  if (simulated == "on-orbit") return "#1a7f37";
  if (simulated == "other-orbit") return "#b58900";
  if (simulated == "not-settled") return "#6c71c4";
  if (simulated == "lost") return "#dc322f";
  if (simulated == "fault") return "#8c1c19";
  if (simulated == "crashed") return "#000000";
  return "#b0b0b0";  // refused
}

// region_*.csv: "x,y" lines, an empty line between pieces (gnuplot's break).
std::vector<std::vector<std::pair<double, double>>> read_polylines(const fs::path& path, const std::string& display) {
  std::vector<std::vector<std::pair<double, double>>> pieces(1);
  std::ifstream file(path, std::ios::binary);
  if (!file) return {};
  std::string line;
  int number = 0;
  while (std::getline(file, line)) {
    ++number;
    if (line.empty()) {
      if (!pieces.back().empty()) pieces.emplace_back();
      continue;
    }
    const size_t comma = line.find(',');
    double x = 0, y = 0;
    if (comma == std::string::npos || !parse_number(std::string_view(line).substr(0, comma), x) ||
        !parse_number(std::string_view(line).substr(comma + 1), y) || !std::isfinite(x) || !std::isfinite(y))
      throw ReportInputError(display, number, "\"" + line + "\" is not a point", "x,y in C locale, or an empty line");
    pieces.back().emplace_back(x, y);
  }
  return pieces;
}

double smallest_step(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  double step = INFINITY;
  for (size_t i = 1; i < values.size(); ++i) step = std::min(step, values[i] - values[i - 1]);
  return step;
}

std::string number(double v) { return display_number(v, 6); }

// map.csv's flags are "yes" or "no".
bool yes(const std::string& flag) { return flag == "yes" || flag == "1" || flag == "true"; }

}  // namespace

std::string sweep_map_svg(const fs::path& dir, const std::string& display_dir, const std::string& x_label,
                          const std::string& y_label) {
  const CsvFile csv(dir / "map.csv", (fs::path(display_dir) / "map.csv").string());
  std::vector<Cell> cells;
  for (size_t row = 0; row < csv.rows(); ++row) {
    Cell c;
    c.index = csv.integer(row, "index");
    c.x = csv.number(row, "x", false);
    c.y = csv.number(row, "y", false);
    c.simulated = std::string(csv.text(row, "simulated"));
    c.exists = std::string(csv.text(row, "analytic_exists"));
    c.radius = csv.number(row, "analytic_spectral_radius");
    c.stable = std::string(csv.text(row, "analytic_stable"));
    c.agrees = std::string(csv.text(row, "agrees"));
    cells.push_back(c);
  }
  if (cells.empty()) return "<p>map.csv holds no cell.</p>";
  std::vector<double> xs, ys;
  for (const Cell& c : cells) {
    xs.push_back(c.x);
    ys.push_back(c.y);
  }
  const auto [x_min, x_max] = std::minmax_element(xs.begin(), xs.end());
  const auto [y_min, y_max] = std::minmax_element(ys.begin(), ys.end());
  double dx = smallest_step(xs), dy = smallest_step(ys);
  if (!std::isfinite(dx)) dx = std::max(1e-9, 0.1 * std::abs(*x_min));
  if (!std::isfinite(dy)) dy = std::max(1e-9, 0.1 * std::abs(*y_min));
  const double x0 = *x_min - dx / 2, x1 = *x_max + dx / 2, y0 = *y_min - dy / 2, y1 = *y_max + dy / 2;

  const double width = 760, height = 560, left = 70, right = 20, top = 20, bottom = 55;
  const double plot_w = width - left - right, plot_h = height - top - bottom;
  const auto px = [&](double x) { return left + (x - x0) / (x1 - x0) * plot_w; };
  const auto py = [&](double y) { return top + (y1 - y) / (y1 - y0) * plot_h; };

  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + number(width) + " " +
                    number(height) + "\" width=\"" + number(width) + "\" height=\"" + number(height) +
                    "\" class=\"sweep-map-svg\" font-family=\"sans-serif\" font-size=\"12\">\n";
  for (const Cell& c : cells) {
    std::string tip = "cell " + std::to_string(c.index) + ": " + x_label + " = " + number(c.x) + ", " + y_label +
                      " = " + number(c.y) + "\nsimulated: " + c.simulated + "\nanalytic: " +
                      (yes(c.exists) ? (yes(c.stable) ? "stable" : "unstable") : "no orbit") +
                      (std::isnan(c.radius) ? "" : " (spectral radius " + display_number(c.radius, 4) + ")") +
                      "\n" + (yes(c.agrees) ? "agrees" : "disagrees") +
                      "\nclick: the cell's record cells/" + std::to_string(c.index) + ".json";
    svg += "<a href=\"cells/" + std::to_string(c.index) + ".json\"><rect class=\"cell\" data-index=\"" +
           std::to_string(c.index) + "\" data-simulated=\"" + escape(c.simulated) + "\" x=\"" +
           number(px(c.x - dx / 2)) + "\" y=\"" + number(py(c.y + dy / 2)) + "\" width=\"" +
           number(plot_w * dx / (x1 - x0)) + "\" height=\"" + number(plot_h * dy / (y1 - y0)) + "\" fill=\"" +
           colour_of(c.simulated) + "\" stroke=\"#fff\" stroke-width=\"0.5\"><title>" + escape(tip) +
           "</title></rect></a>\n";
  }
  // The analytic region over the cells, as the gnuplot map draws it.
  const std::pair<const char*, const char*> edges[] = {{"region_lower.csv", "stroke-width=\"2.5\""},
                                                       {"region_upper.csv", "stroke-width=\"2.5\""},
                                                       {"region_existence.csv", "stroke-width=\"1.5\" stroke-dasharray=\"3 3\""}};
  for (const auto& [name, style] : edges)
    for (const auto& piece : read_polylines(dir / name, (fs::path(display_dir) / name).string())) {
      if (piece.size() < 2) continue;
      svg += "<polyline fill=\"none\" stroke=\"#000\" " + std::string(style) + " points=\"";
      for (const auto& [x, y] : piece) svg += number(px(x)) + "," + number(py(y)) + " ";
      svg += "\"/>\n";
    }
  for (const auto& piece : read_polylines(dir / "region_extra.csv", (fs::path(display_dir) / "region_extra.csv").string()))
    for (const auto& [x, y] : piece)
      svg += "<circle cx=\"" + number(px(x)) + "\" cy=\"" + number(py(y)) + "\" r=\"1.5\" fill=\"#000\"/>\n";
  // Axes with five ticks each.
  svg += "<rect x=\"" + number(left) + "\" y=\"" + number(top) + "\" width=\"" + number(plot_w) + "\" height=\"" +
         number(plot_h) + "\" fill=\"none\" stroke=\"#333\"/>\n";
  for (int i = 0; i <= 4; ++i) {
    const double x = *x_min + (*x_max - *x_min) * i / 4, y = *y_min + (*y_max - *y_min) * i / 4;
    svg += "<text x=\"" + number(px(x)) + "\" y=\"" + number(top + plot_h + 16) + "\" text-anchor=\"middle\">" +
           display_number(x, 4) + "</text>\n";
    svg += "<text x=\"" + number(left - 6) + "\" y=\"" + number(py(y) + 4) + "\" text-anchor=\"end\">" +
           display_number(y, 4) + "</text>\n";
  }
  svg += "<text x=\"" + number(left + plot_w / 2) + "\" y=\"" + number(height - 10) + "\" text-anchor=\"middle\">" +
         escape(x_label) + "</text>\n";
  svg += "<text transform=\"translate(14 " + number(top + plot_h / 2) + ") rotate(-90)\" text-anchor=\"middle\">" +
         escape(y_label) + "</text>\n</svg>";

  std::string legend = "<p class=\"legend\">";
  for (const char* kind : {"on-orbit", "other-orbit", "not-settled", "lost", "fault", "crashed", "refused"})
    legend += "<span class=\"swatch\" style=\"background:" + std::string(colour_of(kind)) + "\"></span>" + kind + " ";
  legend += "<br>Solid lines: the analytic stable region's edges; dotted: the orbit exists above it. "
            "Hover a cell for its values and verdicts; click it for its record.</p>";
  return "<div class=\"sweep-map\">" + svg + "</div>\n" + legend;
}

}  // namespace wiper::html_report

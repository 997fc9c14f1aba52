#pragma once
// Figures drawn by gnuplot from data files: the script is kept beside the
// images (so a user can restyle and re-run it), and each figure is rendered as
// PNG (pngcairo) and SVG.

#include <filesystem>
#include <string>
#include <vector>

namespace wiper::report {

struct GnuplotFigure {
  std::string title;
  std::string x_label;  // with the unit, e.g. "theta [deg]"
  std::string y_label;
  std::vector<std::string> settings;  // extra "set ..." lines
  std::string plot_command;           // the "plot ..." line(s), data paths relative to the directory
  int width_px = 900, height_px = 620;
};

// Writes <stem>.gp, <stem>.png and <stem>.svg into `directory` (which must
// hold the data files the plot command reads). Throws report::OutputError if
// gnuplot is missing or fails, with its message.
void render_figure(const GnuplotFigure& figure, const std::filesystem::path& directory,
                   const std::string& stem);

}  // namespace wiper::report

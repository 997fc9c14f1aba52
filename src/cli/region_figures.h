#pragma once
// The stability figures behind `wiper analytic region`: each computes its rows
// from src/analytic, writes <figure>.csv, and draws it with gnuplot.

#include <filesystem>
#include <optional>
#include <vector>

#include "cli/analysis_report.h"

namespace wiper::cli {

enum class RegionFigure { kFig65a, kFig65b, kFig66, kFig68, kBall };

struct RegionRequest {
  RegionFigure figure = RegionFigure::kFig65a;
  std::filesystem::path out_dir;  // empty: out/region-<figure>
  std::vector<double> e_values;   // empty: the figure's own
  std::optional<double> theta_step_deg;
  std::optional<double> amplitude_step_deg;
  int samples = 400;
  double incline_deg = 15.0;
  int ball_n = 1;
  bool skip_plot = false;
};

// Computes, writes and draws; returns the report (summary figures and files).
Json compute_region(const RegionRequest& request);

// Per figure (region_figures_*.cc).
Json wedge_theta_region(const RegionRequest& request, const std::filesystem::path& dir);
Json square_wedge_region(const RegionRequest& request, const std::filesystem::path& dir);
Json period_two_region(const RegionRequest& request, const std::filesystem::path& dir);
Json ball_region(const RegionRequest& request, const std::filesystem::path& dir);

}  // namespace wiper::cli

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
  // --model planar: the exact planar model's region drawn over B~'s (6.5a,
  // 6.5b, 6.8), at this geometry and frequency (the exact model, unlike B~,
  // depends on omega once the puck or the pivots have a size).
  bool exact = false;
  double puck_radius_m = 0.0;
  double pivot_separation_m = 0.0;
  // Long enough for every orbit of the figures (the thesis's arms have no end):
  // the region is then the geometry's, not the arms' length.
  double arm_length_m = 100.0;
  std::optional<double> omega_radps;  // default: 1.1 pi (6.5), 6.4 rad/s (6.8, the lab's)
  int exact_samples = 40;             // amplitude samples of the exact scan (6.5)
};

// Computes, writes and draws; returns the report (summary figures and files).
Json compute_region(const RegionRequest& request);

// Per figure (region_figures_*.cc).
Json wedge_theta_region(const RegionRequest& request, const std::filesystem::path& dir);
Json square_wedge_region(const RegionRequest& request, const std::filesystem::path& dir);
Json period_two_region(const RegionRequest& request, const std::filesystem::path& dir);
Json ball_region(const RegionRequest& request, const std::filesystem::path& dir);
// The exact planar model over B~ (region_figures_exact.cc).
Json exact_theta_region(const RegionRequest& request, const std::filesystem::path& dir);
Json exact_period_two_region(const RegionRequest& request, const std::filesystem::path& dir);

}  // namespace wiper::cli

#pragma once
// A sweep's stability map: its cells over two varied keys (map.x, map.y),
// each classified by what the simulation did, beside the analytic verdict at
// the same point, with the analytic region's edges drawn over the cells in
// the style of Figs. 6.5 and 6.6 (stable-amplitude edges as solid lines, the
// orbit's existence limit dotted) and Fig. 6.8 (the analytic stable points).

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/sweep/analytic_prediction.h"
#include "analysis/sweep/cell_plan.h"
#include "analysis/sweep/cell_result.h"

namespace wiper::sweep {

// What a cell's run did, for the map:
//   on-orbit      stabilised on the analytic orbit: flights and impact
//                 positions within map.orbit_tolerance (relative), impact
//                 phases within 2 pi times it
//   other-orbit   stabilised on something else (every 1:1 locked motion has
//                 the forced period's flights; its R* and phi* differ)
//   not-settled   ran to the end without settling
//   lost, fault, refused, crashed
std::string simulated_class(const CellResult& cell, double orbit_tolerance);
// The same against another orbit's figures (the exact model's) than the
// record's predicted ones (B~'s).
std::string simulated_class(const CellResult& cell, const OrbitFigures& orbit, double orbit_tolerance);

struct MapCell {
  int index = 0;
  double x = NAN, y = NAN;
  std::string simulated;
  bool has_prediction = false;
  AnalyticPrediction analytic;
  bool agrees = false;  // on-orbit exactly where the analytic orbit is stable
};

std::vector<MapCell> map_cells(const SweepSpec& spec, const std::vector<PlannedCell>& plan,
                               const std::vector<CellResult>& cells);

// Agreement counts: cells compared, agreeing, and the disagreements by
// (analytic verdict, simulated class), with their spectral radii.
nlohmann::json agreement_summary(const std::vector<MapCell>& cells);

// One column of the analytic region along y at a fixed x.
struct RegionColumn {
  double x = 0;
  double existence = NAN;                          // lowest y where the orbit exists (NAN: none)
  std::vector<std::pair<double, double>> stable;   // stable y intervals, refined by bisection
};

// The region over [x0, x1] x [y0, y1], the other coordinates from `base`;
// for the exact model (map.model planar) each point's frequency and pivots
// follow `derive`, as the cells' do.
std::vector<RegionColumn> analytic_region(const MapSpec& map, const OrbitPoint& base, double x0, double x1,
                                          double y0, double y1, int columns, int rows,
                                          const Derivations& derive = {});

// Writes map.csv, the region's edge files and (draw) stability_map.{gp,png,svg}.
// Returns the files written, relative to `out_dir`.
std::vector<std::string> write_stability_map(const SweepSpec& spec, const std::vector<PlannedCell>& plan,
                                             const std::vector<MapCell>& cells,
                                             const std::filesystem::path& out_dir, bool draw);

}  // namespace wiper::sweep

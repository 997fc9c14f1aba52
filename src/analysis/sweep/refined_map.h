#pragma once
// What an adaptive sweep adds to a stability map (refinement.h):
//   refinement.csv  per cell: its level and the box of the plane it stands
//                   for (half the way to its neighbours at its level's spacing)
//   boundary.csv    the mixed squares of the finest level walked: the map's
//                   boundary at that spacing, as lattice coordinates and values
//   refined_map.{gp,png,svg}  the boxes filled by class, finer over coarser

#include <filesystem>
#include <string>
#include <vector>

#include "analysis/sweep/refinement.h"

namespace wiper::sweep {

std::string boundary_csv(const RefinedGrid& grid, const std::vector<Square>& boundary);

// Returns the files written, relative to `out_dir`. Throws report::OutputError.
std::vector<std::string> write_refined_map(const RefinedGrid& grid, const RefinedPlan& plan,
                                           const std::vector<Square>& boundary, const std::filesystem::path& out_dir,
                                           bool draw);

}  // namespace wiper::sweep

#pragma once
// Adaptive sweeps (`wiper sweep --refine LEVELS`, docs/sweeps.md): a stability
// map's grid refined only where its cells disagree. The sweep's two map axes
// are halved LEVELS times into the *fine grid*, a sweep of its own whose cell
// indices, values and scenarios are those of the same sweep file with
// (count - 1) 2^LEVELS + 1 values per axis: a refined sweep's cells are a
// subset of the fine grid's, with the same records.
//
// Level 0 runs the sweep's own grid. Between four neighbouring cells lies a
// *square*; it is mixed when its corners' map classes (stability_map.h's
// simulated_class: the verdict, and on the orbit or elsewhere) are not all
// the same. A square of level k is halved into four of level k + 1 when it is
// mixed or one of its eight neighbours of level k is: the margin catches a
// boundary that bends into a square whose corners happen to agree. Each level
// runs the corners that its squares add. Which cells run depends only on the
// records of the levels before: a refined sweep is as deterministic, resumable
// and shardable (by fine index) as a plain one, a level at a time.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analysis/sweep/cell_plan.h"
#include "analysis/sweep/cell_result.h"
#include "analysis/sweep/sweep_spec.h"

namespace wiper::sweep {

constexpr int kMaxRefineLevels = 8;

// The fine grid of a sweep refined `levels` times. Points are addressed by
// their lattice coordinates along the map's x and y axes, in fine steps.
struct RefinedGrid {
  SweepSpec fine;   // the sweep file at the finest spacing
  int levels = 0;
  int coarse_nx = 0, coarse_ny = 0;
  int fine_nx = 0, fine_ny = 0;
  bool x_first = true;  // the map's x axis is the grid's first (slowest) one

  int step(int level) const { return 1 << (levels - level); }  // a level's spacing, in fine steps
  int index(int i, int j) const { return x_first ? i * fine_ny + j : j * fine_nx + i; }
  int fine_cells() const { return fine_nx * fine_ny; }
};

// Throws scenario::ScenarioError (at the grid) unless the sweep is a grid of
// exactly its map's two axes, each of numbers with at least two values;
// ParameterError("--refine") unless 0 <= levels <= kMaxRefineLevels.
RefinedGrid refined_grid(const SweepSpec& spec, int levels);

// A square of the lattice: its lower corner (i, j) and its side, in fine steps.
struct Square {
  int i = 0, j = 0, side = 1;
  int level = 0;
  bool operator<(const Square& o) const { return i != o.i ? i < o.i : j != o.j ? j < o.j : side < o.side; }
};

struct RefinedCell {
  PlannedCell planned;
  int level = 0;          // the first level whose squares need it
  int i = 0, j = 0;       // its lattice coordinates
  std::string simulated;  // its map class (empty: no record yet)
};

// The walk over the levels, as far as the records allow.
struct RefinedPlan {
  std::vector<RefinedCell> cells;  // every cell of the levels walked, by fine index
  std::vector<int> cells_per_level;
  int levels_planned = 0;          // levels whose cells are known (0..levels + 1)
  std::vector<int> missing;        // cells of the last level planned without a record
  std::vector<Square> finest;      // the squares of the last level planned
  bool walked_all = false;         // every level planned, every record present
  bool complete() const { return walked_all; }
  std::vector<PlannedCell> planned() const;
};

// Looks up a cell's record (nullopt: not finished).
using RecordLookup = std::function<std::optional<CellResult>(const PlannedCell&)>;
// Runs a level's new cells before their records are read (nothing: merge only).
using LevelRunner = std::function<void(int level, const std::vector<PlannedCell>& cells)>;

// Walks the levels: plans each level's new cells, hands them to `run`, reads
// every record the level needs, and stops at the first level with a missing
// record (another shard's, or a cell that did not finish) or after the last.
RefinedPlan walk_refinement(const RefinedGrid& grid, const RecordLookup& records, const LevelRunner& run);

// The squares of `plan.finest` whose corners disagree: the boundary at the
// finest spacing walked (every square of it when the walk is complete).
std::vector<Square> mixed_squares(const RefinedPlan& plan);

}  // namespace wiper::sweep

#pragma once
// The cells of a sweep, resolved before anything runs: each cell's scenario is
// the base with the sweep's `set:` values, then the cell's own values, then
// the derived ones, applied as --set overrides would be, and loaded strictly.
// A value the scenario refuses stops the whole sweep here, at the sweep
// file's line and column. A cell's identity is its index and the hash of its
// resolved scenario (scenario/writer.h's to_yaml), so that a restarted sweep
// recognises the cells it finished and a changed sweep file does not reuse
// stale ones.

#include <string>
#include <vector>

#include "analysis/sweep/cell_derivations.h"
#include "analysis/sweep/sweep_spec.h"
#include "scenario/scenario.h"

namespace wiper::sweep {

struct PlannedCell {
  int index = 0;                   // 0-based, in the grid's order (first axis slowest) or the list's
  KeyValues values;                // the cell's own values (the sweep's varied keys)
  KeyValues derived;               // what `derive:` set
  scenario::Scenario scenario;     // what runs (without the derived values when refused)
  std::string hash;                // 16 hex digits: FNV-1a of the resolved scenario (and refusal)
  std::string refusal;             // non-empty: the cell cannot run (e.g. no orbit at its amplitude)
};

// Throws scenario::ScenarioError (located in the sweep file or the base) when
// a cell's scenario is refused.
std::vector<PlannedCell> plan_cells(const SweepSpec& spec);
// Only the cells at these indices (valid ones, of a grid or a list), in this
// order: what an adaptive sweep (refinement.h) runs of its finest grid.
std::vector<PlannedCell> plan_cells(const SweepSpec& spec, const std::vector<int>& indices);

// The values of the cell at `index` of a grid (first axis slowest).
KeyValues grid_values(const std::vector<Axis>& grid, int index);

// 64-bit FNV-1a, as 16 lower-case hex digits: stable across machines and runs.
std::string fnv1a_hex(const std::string& text);

}  // namespace wiper::sweep

// Adaptive sweeps' planning (refinement.h) on made-up records: the fine grid
// holds the coarse one's values bit for bit, the walk refines only where
// neighbours disagree, finds the same boundary as the whole fine grid, and
// stops at the first level with a missing record.
#include "analysis/sweep/refinement.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sweep_files.h"
#include "core/parameter_error.h"
#include "scenario/scenario_error.h"

namespace wiper::sweep {
namespace {

double value(const PlannedCell& cell, const std::string& key) {
  for (const auto& [k, text] : cell.values)
    if (k == key) return std::stod(text);
  return NAN;
}

// A made-up map: no orbit below a slanted line, a lost band above it, and
// a not-settled blob in the middle.
std::optional<CellResult> made_up(const PlannedCell& cell) {
  const double theta = value(cell, "plant.theta_deg"), amplitude = value(cell, "controller.parameters.amplitude_deg");
  CellResult record;
  record.index = cell.index;
  record.hash = cell.hash;
  if (amplitude < 4 + 0.15 * (theta - 20)) record.verdict = "refused";
  else if (std::hypot((theta - 38) / 6, (amplitude - 12) / 3) < 1) record.verdict = "completed";
  else record.verdict = "lost";
  return record;
}

SweepSpec spec_in(const test::TempDir& dir, int theta_count, int amplitude_count) {
  dir.write("base.yaml", test::kMapBase);
  const auto file = dir.write("s.yaml", "base: base.yaml\ngrid:\n  plant.theta_deg: {from: 20, to: 60, count: " +
                                            std::to_string(theta_count) +
                                            "}\n  controller.parameters.amplitude_deg: {from: 2, to: 20, count: " +
                                            std::to_string(amplitude_count) + "}\nmap: {analytic: period-one}\n");
  return load_sweep(file);
}

std::vector<std::pair<int, int>> corners(const std::vector<Square>& squares) {
  std::vector<std::pair<int, int>> out;
  for (const Square& q : squares) {
    EXPECT_EQ(q.side, 1);
    out.emplace_back(q.i, q.j);
  }
  return out;
}

TEST(Refinement, FineGridHoldsTheCoarseValuesBitForBit) {
  const test::TempDir dir("refine-values");
  const RefinedGrid grid = refined_grid(spec_in(dir, 21, 19), 3);
  EXPECT_EQ(grid.fine_nx, 161);
  EXPECT_EQ(grid.fine_ny, 145);
  const SweepSpec coarse = spec_in(dir, 21, 19);
  for (int i = 0; i < 21; ++i)
    EXPECT_EQ(grid.fine.grid[0].values[static_cast<std::size_t>(8 * i)].scalar,
              coarse.grid[0].values[static_cast<std::size_t>(i)].scalar);
  // And the fine grid is the sweep file written with the finer count.
  const test::TempDir other("refine-values-fine");
  const SweepSpec fine = spec_in(other, 161, 145);
  for (std::size_t k = 0; k < 145; ++k) EXPECT_EQ(grid.fine.grid[1].values[k].scalar, fine.grid[1].values[k].scalar);
  EXPECT_EQ(grid.index(8, 16), 8 * 145 + 16);  // theta is the grid's first axis
}

TEST(Refinement, RefusesWhatItCannotRefine) {
  const test::TempDir dir("refine-refuse");
  dir.write("base.yaml", test::kMapBase);
  const auto three = dir.write("three.yaml",
                               "base: base.yaml\ngrid: {plant.theta_deg: [30, 40], controller.parameters.amplitude_deg: "
                               "[8, 12], plant.restitution: [0.5, 0.6]}\nmap: {x: plant.theta_deg, "
                               "y: controller.parameters.amplitude_deg}\n");
  EXPECT_THROW(refined_grid(load_sweep(three), 2), scenario::ScenarioError);
  const auto one_value = dir.write("one.yaml", "base: base.yaml\ngrid: {plant.theta_deg: [30, 40], "
                                               "controller.parameters.amplitude_deg: [8]}\n");
  EXPECT_THROW(refined_grid(load_sweep(one_value), 2), scenario::ScenarioError);
  EXPECT_THROW(refined_grid(spec_in(dir, 5, 5), 9), ParameterError);
  // A list axis is refined at its midpoints, its own values kept as written.
  const auto list = dir.write("list.yaml", "base: base.yaml\ngrid: {plant.theta_deg: [30, 40, 45], "
                                           "controller.parameters.amplitude_deg: [8, 12]}\n");
  const RefinedGrid grid = refined_grid(load_sweep(list), 1);
  ASSERT_EQ(grid.fine.grid[0].values.size(), 5u);
  EXPECT_EQ(grid.fine.grid[0].values[1].scalar, "35");
  EXPECT_EQ(grid.fine.grid[0].values[3].scalar, "42.5");
}

TEST(Refinement, FindsTheWholeFineGridsBoundaryFromFewerCells) {
  const test::TempDir dir("refine-walk");
  const RefinedGrid refined = refined_grid(spec_in(dir, 11, 10), 2);
  const RefinedPlan walk = walk_refinement(refined, made_up, {});
  ASSERT_TRUE(walk.complete());
  ASSERT_EQ(walk.cells_per_level.size(), 3u);
  EXPECT_EQ(walk.cells_per_level[0], 110);

  const test::TempDir other("refine-walk-fine");
  const RefinedGrid whole = refined_grid(spec_in(other, 41, 37), 0);
  const RefinedPlan full = walk_refinement(whole, made_up, {});
  ASSERT_TRUE(full.complete());
  EXPECT_EQ(full.cells.size(), 41u * 37u);
  const auto boundary = corners(mixed_squares(walk));
  EXPECT_FALSE(boundary.empty());
  EXPECT_EQ(boundary, corners(mixed_squares(full)));
  EXPECT_LT(walk.cells.size(), full.cells.size() / 2) << walk.cells.size();
  // Cells are the fine grid's: same index, same hash, same values.
  for (const RefinedCell& cell : walk.cells) {
    const PlannedCell& same = full.cells[static_cast<std::size_t>(cell.planned.index)].planned;
    EXPECT_EQ(cell.planned.hash, same.hash);
    EXPECT_EQ(cell.planned.values, same.values);
  }
}

TEST(Refinement, StopsAtTheFirstLevelWithAMissingRecord) {
  const test::TempDir dir("refine-missing");
  const RefinedGrid grid = refined_grid(spec_in(dir, 11, 10), 2);
  const RefinedPlan all = walk_refinement(grid, made_up, {});
  // Without one level-1 cell's record the walk ends at level 1.
  int absent = -1;
  for (const RefinedCell& cell : all.cells)
    if (cell.level == 1) absent = cell.planned.index;
  std::vector<int> levels_run;
  const RefinedPlan partial = walk_refinement(
      grid,
      [&](const PlannedCell& cell) { return cell.index == absent ? std::nullopt : made_up(cell); },
      [&](int level, const std::vector<PlannedCell>&) { levels_run.push_back(level); });
  EXPECT_FALSE(partial.complete());
  EXPECT_EQ(partial.levels_planned, 2);
  EXPECT_EQ(partial.missing, std::vector<int>{absent});
  EXPECT_EQ(levels_run, (std::vector<int>{0, 1}));
}

}  // namespace
}  // namespace wiper::sweep

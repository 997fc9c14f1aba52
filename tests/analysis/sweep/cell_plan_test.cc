// Planning a sweep: cells in grid order (first axis slowest), each a strictly
// loaded scenario with its identity hash; refusals located in the sweep file.
#include "analysis/sweep/cell_plan.h"

#include <gtest/gtest.h>

#include <set>

#include "core/units.h"
#include "scenario/scenario_error.h"
#include "sweep_files.h"

namespace wiper::sweep {
namespace {

std::vector<PlannedCell> plan(const test::TempDir& dir, const std::string& sweep) {
  dir.write("base.yaml", test::kMapBase);
  return plan_cells(load_sweep(dir.write("s.yaml", sweep)));
}

TEST(CellPlan, GridOrderFirstAxisSlowest) {
  const test::TempDir dir("plan-order");
  const auto cells = plan(dir,
                          "base: base.yaml\n"
                          "grid: {plant.theta_deg: [38, 40], controller.parameters.amplitude_deg: [11, 12, 13]}\n"
                          "set: {plant.restitution: 0.6}\n");
  ASSERT_EQ(cells.size(), 6u);
  EXPECT_EQ(cells[4].values, (KeyValues{{"plant.theta_deg", "40"}, {"controller.parameters.amplitude_deg", "12"}}));
  EXPECT_DOUBLE_EQ(cells[4].scenario.plant.theta_rad, deg_to_rad(40));
  EXPECT_EQ(cells[4].scenario.controller.parameters.at("amplitude_deg"), "12");
  EXPECT_EQ(cells[2].scenario.controller.parameters.at("amplitude_deg"), "13");
  for (const PlannedCell& cell : cells) EXPECT_DOUBLE_EQ(cell.scenario.plant.restitution, 0.6);
  std::set<std::string> hashes;
  for (const PlannedCell& cell : cells) hashes.insert(cell.hash);
  EXPECT_EQ(hashes.size(), 6u);  // distinct scenarios, distinct identities
}

TEST(CellPlan, IdentityIsStableAndFollowsTheScenario) {
  const test::TempDir dir("plan-hash");
  const std::string sweep = "base: base.yaml\ngrid: {plant.theta_deg: [38, 40]}\n";
  const auto first = plan(dir, sweep);
  const auto again = plan(dir, sweep);
  EXPECT_EQ(first[1].hash, again[1].hash);
  const auto edited = plan(dir, sweep + "set: {stop.impacts: 21}\n");
  EXPECT_NE(first[1].hash, edited[1].hash);
  EXPECT_EQ(fnv1a_hex(""), "cbf29ce484222325");  // FNV-1a's offset basis
  EXPECT_EQ(fnv1a_hex("a"), "af63dc4c8601ec8c");
}

TEST(CellPlan, RefusedValueNamesTheSweepFile) {
  const test::TempDir dir("plan-refuse");
  try {
    plan(dir, "base: base.yaml\ngrid:\n  plant.theta_deg: [40, 95]\n");
    FAIL() << "accepted";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("plant.theta_deg: 95 is out of range"), std::string::npos) << e.what();
  }
  try {
    plan(dir, "base: base.yaml\ngrid:\n  plant.restitutoin: [0.5]\n");
    FAIL() << "accepted";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:3:3: plant.restitutoin: unknown key"), std::string::npos) << e.what();
    EXPECT_EQ(e.suggestion(), "restitution");
  }
}

TEST(CellPlan, DerivedFrequencyAndRefusedCells) {
  const test::TempDir dir("plan-derive");
  const auto cells = plan(dir,
                          "base: base.yaml\n"
                          "grid: {controller.parameters.amplitude_deg: [2, 12]}\n"
                          "derive: {omega_for_impact_distance_m: 0.7}\n");
  // 2 deg is below the orbit's minimum at 40 deg and e = 0.5 ((6.58)): the
  // map plant refuses it when the cell runs, not here (omega exists).
  ASSERT_EQ(cells[1].derived.size(), 1u);
  EXPECT_EQ(cells[1].derived[0].first, "controller.parameters.omega_radps");
  // The existing scenario's 4.0734 rad/s is the same 0.70 m orbit.
  EXPECT_NEAR(std::stod(cells[1].scenario.controller.parameters.at("omega_radps")), 4.0734, 1e-4);
  const auto thrown = plan(dir,
                           "base: base.yaml\n"
                           "grid: {controller.parameters.amplitude_deg: [2, 12]}\n"
                           "set: {plant.backend: physics, initial: {orbit: ~, throw: {position_m: [0, 1]}}}\n"
                           "derive: {throw_at_orbit_apex: true}\n");
  EXPECT_NE(thrown[0].refusal.find("physical minimum"), std::string::npos) << thrown[0].refusal;
  EXPECT_TRUE(thrown[1].refusal.empty()) << thrown[1].refusal;
  EXPECT_EQ(thrown[1].scenario.initial.kind, scenario::InitialKind::kThrow);
}

}  // namespace
}  // namespace wiper::sweep

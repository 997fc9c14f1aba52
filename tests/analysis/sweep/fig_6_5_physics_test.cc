// Fig. 6.5(a) on the rigid-body plant (sweeps/fig_6_5_physics.yaml): the
// period-one orbit over (theta, A) at e = 0.5 beside the analytic region of
// B~ (6.60). What is true today, measured (17 x 17 cells, 100 impacts each,
// docs/sweeps.md): the cells agree where both say "no stable orbit", but no
// cell of the analytic region keeps the puck. Every one of them is lost
// within about ten impacts: the arms pivot 5 cm either side of the centre
// wedge's vertex, so at the orbit's impact point the arm's surface moves
// about 6% slower than the map's orbit needs (a lever of 0.658 m about the
// pivot against 0.70 m from the vertex), each impact gives back too little
// energy, and the impacts walk down the arms until the puck falls past the
// pivots. The test pins that finding; when the physics or the start
// changes so that the region holds, it fails and must be updated.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/run_wiper.h"

namespace wiper::test {
namespace {

TEST(Fig65Physics, AnalyticRegionAgainstThePhysicsPlant) {
  const auto out = fresh_directory("fig65-physics");
  const CommandResult run = run_wiper("sweep " + std::string(WIPER_SOURCE_DIR) + "/sweeps/fig_6_5_physics.yaml --out " +
                                      out.string() + " --jobs 2 --json");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const auto report = nlohmann::json::parse(run.out);
  const auto& agreement = report["merge"]["map"]["agreement"];
  const int compared = agreement["compared"], agree = agreement["agree"];
  std::printf("agreement %d of %d cells (%.1f %%)\n%s\n", agree, compared, 100.0 * agree / compared,
              agreement["disagreements_by_kind"].dump(2).c_str());
  EXPECT_EQ(compared, 289);
  int analytic_stable = 0, lost_in_region = 0;
  for (const auto& d : agreement["disagreements"]) {
    ++analytic_stable;
    lost_in_region += d["simulated"] == "lost";
    EXPECT_EQ(d["analytic"], "stable") << d.dump();  // the physics never holds an orbit B~ calls unstable
  }
  // Every disagreement is an analytic-stable cell; nearly all are lost.
  EXPECT_GE(analytic_stable, 20);
  EXPECT_GE(lost_in_region, analytic_stable - 2);
  EXPECT_EQ(compared - agree, analytic_stable);
  std::filesystem::remove_all(out);
}

// With the pivots where the map's lever is the puck's (lever_exact_pivots) and
// ideal arms, the region holds: every analytic-stable cell but at most two
// settles on its orbit, and the physics holds a band of cells beyond the
// map's upper edge that B~ calls unstable (docs/sweeps.md).
TEST(Fig65Physics, WithLeverExactPivotsTheRegionHoldsAndGrows) {
  const auto out = fresh_directory("fig65-physics-lever");
  const CommandResult run = run_wiper("sweep " + std::string(WIPER_SOURCE_DIR) +
                                      "/sweeps/fig_6_5_physics_lever.yaml --out " + out.string() +
                                      " --jobs 2 --no-plot --json");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const auto agreement = nlohmann::json::parse(run.out)["merge"]["map"]["agreement"];
  std::printf("agreement %d of %d cells\n%s\n", agreement["agree"].get<int>(), agreement["compared"].get<int>(),
              agreement["disagreements_by_kind"].dump(2).c_str());
  int missed = 0, beyond = 0;
  for (const auto& d : agreement["disagreements"]) {
    missed += d["analytic"] == "stable";
    beyond += d["analytic"] == "unstable" && d["simulated"] == "on-orbit";
  }
  EXPECT_LE(missed, 2);
  EXPECT_GE(beyond, 5);
  EXPECT_GE(agreement["fraction"].get<double>(), 0.9);
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace wiper::test

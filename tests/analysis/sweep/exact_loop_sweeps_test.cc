// The ideal physics sweeps of Figs. 6.5 and 6.8 (sweeps/fig_6_*_physics_ideal
// and _lever), each run once and merged against B~'s region and against the
// exact planar model's (--analytic-model planar). Ideal mode is the exact
// model, so the second must agree cell by cell except where docs/sweeps.md
// explains why not: orbits of exact radius just above 1 that 100 impacts are
// too few to leave, one that has not settled, and (machine geometry, Fig. 6.8)
// cells that start on B~'s orbit outside the exact orbit's basin.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/run_wiper.h"

namespace wiper::test {
namespace {

struct Scored {
  nlohmann::json map, exact;
};

Scored run_and_score(const std::string& name) {
  const auto out = fresh_directory(name), exact = fresh_directory(name + "-exact");
  const std::string sweep = std::string(WIPER_SOURCE_DIR) + "/sweeps/" + name + ".yaml";
  const CommandResult run =
      run_wiper("sweep " + sweep + " --out " + out.string() + " --jobs 2 --no-plot --no-report --json");
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  const CommandResult merged = run_wiper("sweep merge " + sweep + " --from " + out.string() + " --out " +
                                         exact.string() + " --analytic-model planar --no-plot --no-report --json");
  EXPECT_EQ(merged.exit_code, 0) << merged.out << merged.err;
  Scored scored{nlohmann::json::parse(run.out)["merge"]["map"]["agreement"],
                nlohmann::json::parse(merged.out)["map"]["agreement"]};
  std::printf("[measured] %s: B~ %d of %d, exact %d of %d\n%s\n", name.c_str(), scored.map["agree"].get<int>(),
              scored.map["compared"].get<int>(), scored.exact["agree"].get<int>(),
              scored.exact["compared"].get<int>(), scored.exact["disagreements"].dump(1).c_str());
  std::filesystem::remove_all(out);
  std::filesystem::remove_all(exact);
  return scored;
}

TEST(ExactLoopSweeps, Fig65MachineGeometryAgreesWithTheExactRegionEverywhere) {
  const Scored s = run_and_score("fig_6_5_physics_ideal");
  EXPECT_EQ(s.exact["compared"], 289);
  EXPECT_EQ(s.exact["agree"], 289);
  EXPECT_LE(s.map["agree"].get<int>(), 265);  // B~'s region misses the machine's
}

TEST(ExactLoopSweeps, Fig65LeverExactDisagreesOnlyJustAboveTheUpperEdge) {
  const Scored s = run_and_score("fig_6_5_physics_lever");
  EXPECT_GE(s.exact["agree"].get<int>(), 285);
  EXPECT_GT(s.exact["agree"].get<int>(), s.map["agree"].get<int>());
  for (const auto& d : s.exact["disagreements"]) {
    EXPECT_EQ(d["analytic"], "unstable") << d.dump();
    EXPECT_EQ(d["simulated"], "on-orbit") << d.dump();
    EXPECT_LT(d["spectral_radius"].get<double>(), 1.05) << d.dump();  // 100 impacts too few to leave it
  }
}

TEST(ExactLoopSweeps, Fig68DisagreementsAreTheExplainedCells) {
  const Scored lever = run_and_score("fig_6_8_physics_lever");
  EXPECT_GE(lever.exact["agree"].get<int>(), 168);
  for (const auto& d : lever.exact["disagreements"]) {
    EXPECT_EQ(d["simulated"], "not-settled") << d.dump();
    EXPECT_GT(d["spectral_radius"].get<double>(), 0.95) << d.dump();  // slow: 100 impacts too few
  }
  const Scored machine = run_and_score("fig_6_8_physics_ideal");
  EXPECT_GE(machine.exact["agree"].get<int>(), 163);
  EXPECT_GT(machine.exact["agree"].get<int>(), machine.map["agree"].get<int>());
  for (const auto& d : machine.exact["disagreements"]) {
    EXPECT_EQ(d["analytic"], "stable") << d.dump();
    EXPECT_EQ(d["simulated"], "lost") << d.dump();  // started on B~'s orbit, outside the exact basin
    EXPECT_LE(d["x"].get<double>(), 41.5) << d.dump();
  }
}

}  // namespace
}  // namespace wiper::test

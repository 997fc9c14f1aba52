// The bundled sweeps of Figs. 6.6 and 6.8 (sweeps/fig_6_6_*.yaml,
// sweeps/fig_6_8_*.yaml), pinned to what they measure today (docs/sweeps.md):
// on the map B~ the simulated cells reproduce the analytic regions; on the
// physics plant the period-two region is lost on the machine's geometry and
// held with lever-exact pivots in ideal mode. When the models change so that
// a finding no longer holds, the test fails and the documentation must follow.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/run_wiper.h"

namespace wiper::test {
namespace {

nlohmann::json agreement_of(const std::string& sweep) {
  const auto out = fresh_directory(sweep);
  const CommandResult run = run_wiper("sweep " + std::string(WIPER_SOURCE_DIR) + "/sweeps/" + sweep + ".yaml --out " +
                                      out.string() + " --jobs 2 --no-plot --json");
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  std::filesystem::remove_all(out);
  const auto agreement = nlohmann::json::parse(run.out)["merge"]["map"]["agreement"];
  std::printf("[measured] %s: %d of %d cells agree\n%s\n", sweep.c_str(), agreement["agree"].get<int>(),
              agreement["compared"].get<int>(), agreement["disagreements_by_kind"].dump().c_str());
  return agreement;
}

int count(const nlohmann::json& agreement, const std::string& simulated, const std::string& analytic) {
  int n = 0;
  for (const auto& d : agreement["disagreements"]) n += d["simulated"] == simulated && d["analytic"] == analytic;
  return n;
}

TEST(Fig66Fig68Sweeps, TheMapReproducesTheAnalyticRegions) {
  for (const char* sweep : {"fig_6_6_map", "fig_6_6_map_period_two", "fig_6_8_map"}) {
    const auto agreement = agreement_of(sweep);
    EXPECT_GE(agreement["fraction"].get<double>(), 0.99) << sweep;
    // The map never holds an orbit it calls unstable.
    EXPECT_EQ(count(agreement, "on-orbit", "unstable"), 0) << sweep;
  }
}

TEST(Fig66Fig68Sweeps, ThePeriodTwoRegionOnThePhysicsNeedsTheMapsLever) {
  // Machine geometry: every analytic-stable cell lost.
  const auto machine = agreement_of("fig_6_8_physics");
  EXPECT_EQ(machine["compared"].get<int>() - machine["agree"].get<int>(), count(machine, "lost", "stable"));
  EXPECT_GE(count(machine, "lost", "stable"), 10);
  // Lever-exact pivots, ideal mode: no analytic-stable cell is missed.
  const auto lever = agreement_of("fig_6_8_physics_lever");
  for (const auto& d : lever["disagreements"]) EXPECT_EQ(d["analytic"], "unstable") << d.dump();
  EXPECT_GE(lever["fraction"].get<double>(), 0.97);
}

}  // namespace
}  // namespace wiper::test

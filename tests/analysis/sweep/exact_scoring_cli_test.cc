// One sweep scored twice from the same cells (wiper sweep merge
// --analytic-model): the exact planar model as the plant (a point puck on one
// pivot, theta 40 deg, e = 0.5), three amplitudes. At 15.5 deg the orbit is
// above B~'s region (its upper edge 14.911 deg) but inside the exact model's
// (15.963 deg): the cell settles on it, which B~'s verdict calls a
// disagreement and the exact model's does not.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "analysis/sweep/sweep_files.h"
#include "cli/run_wiper.h"

namespace wiper::test {
namespace {

constexpr const char* kExactPlanarBase = R"(name: exact-planar-orbit
plant:
  kind: wiper
  backend: exact-planar
  theta_deg: 40
  restitution: 0.5
  pivot_separation_m: 0
controller:
  name: sinusoidal
  parameters: {amplitude_deg: 12, omega_radps: 4.0734, m: 1}
initial:
  orbit: {n: 1, m: 1, perturbation: 0.01}
stop:
  impacts: 200
)";

TEST(ExactScoringSweep, TheSameCellsAgreeWithTheExactRegionWhereBTildesDisagrees) {
  sweep::test::TempDir dir("exact-scoring");
  dir.write("base.yaml", kExactPlanarBase);
  const std::string sweep =
      dir.write("s.yaml", "base: base.yaml\n"
                          "grid: {plant.theta_deg: [40], controller.parameters.amplitude_deg: [12, 15.5, 17]}\n"
                          "map: {analytic: period-one}\n")
          .string();
  const std::string out = (dir.path() / "out").string(), exact = (dir.path() / "exact").string();
  const CommandResult run = run_wiper("sweep " + sweep + " --out " + out + " --jobs 2 --no-plot --no-report --json");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const auto map = nlohmann::json::parse(run.out)["merge"]["map"];
  EXPECT_EQ(map["model"], "map");
  EXPECT_EQ(map["agreement"]["agree"], 2) << map.dump(2);
  EXPECT_EQ(map["agreement"]["disagreements_by_kind"]["analytic unstable, simulated on-orbit"], 1);
  EXPECT_EQ(map["agreement"]["disagreements"][0]["y"], 15.5);

  const CommandResult merged = run_wiper("sweep merge " + sweep + " --from " + out + " --out " + exact +
                                         " --analytic-model planar --no-plot --no-report --json");
  ASSERT_EQ(merged.exit_code, 0) << merged.out << merged.err;
  const auto exact_map = nlohmann::json::parse(merged.out)["map"];
  EXPECT_EQ(exact_map["model"], "planar");
  EXPECT_EQ(exact_map["agreement"]["compared"], 3);
  EXPECT_EQ(exact_map["agreement"]["agree"], 3) << exact_map.dump(2);
  const std::string csv = read_text(dir.path() / "exact" / "map.csv");
  EXPECT_NE(csv.find("1,40,15.5,on-orbit,yes,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("2,40,17,not-settled,yes,"), std::string::npos) << csv;

  const CommandResult refused = run_wiper("sweep merge " + sweep + " --out " + exact + " --analytic-model exact");
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.err.find("analytic-model"), std::string::npos) << refused.err;
}

}  // namespace
}  // namespace wiper::test

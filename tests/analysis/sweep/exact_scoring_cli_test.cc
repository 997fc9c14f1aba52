// One sweep scored twice from the same cells (wiper sweep merge
// --analytic-model): the exact planar model as the plant (a point puck on one
// pivot, theta 40 deg, e = 0.5), three amplitudes. At 15.5 deg the orbit is
// above B~'s region (its upper edge 14.911 deg) but inside the exact model's
// (15.963 deg): the cell settles on it, which B~'s verdict calls a
// disagreement and the exact model's does not.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <map>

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

// A cell of sweeps/fig_6_8_physics_ideal.yaml (machine geometry, ideal mode)
// that the exact model calls stable but that is lost from the sweep's start,
// 1% off B~'s orbit: thrown onto the exact orbit instead (halfway through its
// right-to-left flight, as `wiper analytic fixed-point --model planar` gives
// it), the physics holds that orbit.
TEST(ExactScoringSweep, PhysicsHoldsTheExactOrbitWhereTheSweepsStartIsOutsideItsBasin) {
  sweep::test::TempDir dir("exact-throw");
  const CommandResult cell =
      run_wiper("sweep " WIPER_SOURCE_DIR "/sweeps/fig_6_8_physics_ideal.yaml --cell 34");  // (41, 8.2) deg
  ASSERT_EQ(cell.exit_code, 0) << cell.err;
  const std::string scenario = dir.write("cell.yaml", cell.out).string();
  const std::string omega = "6.711934465875607";  // the cell's derived frequency
  ASSERT_NE(cell.out.find("omega_radps: " + omega), std::string::npos) << cell.out;
  const CommandResult fixed = run_wiper(
      "analytic fixed-point --model planar --n 2 --m 1 --theta-deg 41 --e 0.5 --amplitude-deg 8.2 --omega " +
      omega + " --puck-radius-m 0.03 --pivot-separation-m 0.1 --json");
  ASSERT_EQ(fixed.exit_code, 0) << fixed.err;
  const auto report = nlohmann::json::parse(fixed.out);
  EXPECT_EQ(report["verdict"], "stable");
  std::map<std::string, double> halfway;
  double right_contact_m = NAN;
  for (const auto& q : report["quantities"]) {
    const std::string name = q["name"];
    const std::string prefix = "halfway through the right-to-left flight, exact: ";
    if (name.rfind(prefix, 0) == 0) halfway[name.substr(prefix.size())] = q["value"];
    if (name == "right impact distance from the pivot, exact") right_contact_m = q["value"];
  }
  ASSERT_EQ(halfway.size(), 5u) << fixed.out;
  char throw_set[400];
  std::snprintf(throw_set, sizeof throw_set,
                "{throw: {position_m: [%.17g, %.17g], velocity_mps: [%.17g, %.17g], time_s: %.17g}}", halfway["x"],
                halfway["y"], halfway["vx"], halfway["vy"], halfway["t"]);
  const std::string out = (dir.path() / "run").string();
  const CommandResult run = run_wiper("run " + scenario + " --set initial=~ --set \"initial=" + throw_set +
                                      "\" --set stop.impacts=100 --set 'output.write=[summary]' --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const auto summary = nlohmann::json::parse(read_text(dir.path() / "run" / "summary.json"));
  EXPECT_EQ(summary["outcome"], "stabilised");
  EXPECT_EQ(summary["true_impacts"], 100);
  // On the exact orbit: its right impacts where the exact model puts them (B~'s lie 5% farther out).
  EXPECT_NEAR(summary["steady_state"]["position_mean_m"][0].get<double>(), right_contact_m, 1e-3 * right_contact_m);
  EXPECT_LT(summary["steady_state"]["flight_after_std_s"][0].get<double>(), 1e-4);
}

}  // namespace
}  // namespace wiper::test

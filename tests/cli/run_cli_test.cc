// `wiper run` end to end on the bundled scenarios: their expected outcomes,
// byte-identical repeats, a lost puck's exit code and kept records.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_directory_reading.h"
#include "run_wiper.h"

namespace wiper::test {
namespace {

using nlohmann::json;

json run_bundled(const std::string& name, const std::filesystem::path& dir) {
  const CommandResult result = run_wiper("run " + bundled(name) + " --json --out " + dir.string());
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
  return json::parse(result.out);
}

TEST(WiperRun, Chapter7ClosedLoopTracksThePeriodOneStretch) {
  const auto dir = fresh_directory("run-ch7");
  const json summary = run_bundled("wiper_chapter7_closed_loop", dir);
  EXPECT_EQ(summary["outcome"], "completed");
  const auto impacts = true_impacts(dir);
  ASSERT_EQ(impacts.size(), 130u);
  for (size_t k = 20; k < 47; ++k)  // closed loop, period-one reference
    EXPECT_NEAR(impacts[k].t_s - impacts[k - 1].t_s, M_PI / (1.1 * M_PI), 1e-3) << "impact " << k + 1;
  for (const char* file : {"scenario.yaml", "summary.json", "flights.png", "flights.svg"})
    EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
  std::filesystem::remove_all(dir);
}

TEST(WiperRun, OpenLoopPeriodOneSettlesOnPiOverOmega) {
  const auto dir = fresh_directory("run-open");
  const json summary = run_bundled("wiper_period_one_open_loop", dir);
  EXPECT_EQ(summary["outcome"], "stabilised");
  const json& steady = summary["steady_state"];
  EXPECT_NEAR(steady["flight_mean_s"].get<double>(), M_PI / 4.0734, 1e-5);
  EXPECT_LT(steady["flight_std_s"].get<double>(), 1e-5);
  // The fixed point's own figures, beside the simulated ones.
  EXPECT_NEAR(steady["predicted_flight_s"].get<double>(), steady["flight_mean_s"].get<double>(), 1e-6);
  for (int edge = 0; edge < 2; ++edge) {
    EXPECT_NEAR(steady["position_mean_m"][edge].get<double>(), steady["predicted_position_m"][edge].get<double>(),
                1e-5);
    EXPECT_NEAR(steady["phase_mean_rad"][edge].get<double>(), steady["predicted_phase_rad"][edge].get<double>(),
                1e-4);
  }
  // (6.57): impacts 0.70 m from the vertex.
  EXPECT_NEAR(true_impacts(dir).back().position_m, 0.70, 0.005);
  std::filesystem::remove_all(dir);
}

TEST(WiperRun, DeadbeatReachesTheReferenceAtTheThirdImpact) {
  const auto dir = fresh_directory("run-deadbeat");
  run_bundled("ball_deadbeat_figure_4_3", dir);
  const auto impacts = true_impacts(dir);
  ASSERT_EQ(impacts.size(), 15u);
  for (size_t k = 2; k < 6; ++k) EXPECT_NEAR(impacts[k].position_m, 0.0, 1e-9) << "impact " << k + 1;
  for (size_t k = 6; k < 15; ++k) EXPECT_NEAR(impacts[k].position_m, 0.2, 1e-9) << "impact " << k + 1;
  std::filesystem::remove_all(dir);
}

// Fig. 4.4: with e believed 0.7 and truly 0.5, gamma_stat brings the velocity
// to the reference (flights of 2 v / g = 1 s) and leaves a static position
// error (measured -0.2407 m; (4.18), linear in Delta e, predicts -0.173 m).
TEST(WiperRun, GammaStatRejectsAWrongRestitutionInVelocityNotInPosition) {
  const auto dir = fresh_directory("run-fig44");
  const json summary = run_bundled("ball_deadbeat_figure_4_4", dir);
  EXPECT_NEAR(summary["steady_state"]["flight_mean_s"].get<double>(), 1.0, 1e-6);
  const auto impacts = true_impacts(dir);
  EXPECT_NEAR(impacts.back().position_m, -0.2407, 1e-3);
  std::filesystem::remove_all(dir);
}

TEST(WiperRun, BlindMirrorLawSettlesOnTheReferenceEnergy) {
  const auto dir = fresh_directory("run-mirror");
  const json summary = run_bundled("ball_blind_mirror", dir);
  EXPECT_EQ(summary["outcome"], "stabilised");
  EXPECT_NEAR(summary["steady_state"]["flight_mean_s"].get<double>(), 1.0, 1e-6);
  std::filesystem::remove_all(dir);
}

// Section 7.2: two phase-locked balls, the left edge 0.7 pi / 2 pi of the
// period behind the right one.
TEST(WiperRun, SquareWedgeEdgesArePhaseLocked) {
  const auto dir = fresh_directory("run-square");
  run_bundled("square_wedge_phase_locked", dir);
  const auto impacts = true_impacts(dir);
  ASSERT_EQ(impacts.size(), 400u);
  const Impact& right = impacts[396];
  const Impact& left = impacts[397];
  ASSERT_EQ(right.arm, 0);
  ASSERT_EQ(left.arm, 1);
  EXPECT_NEAR(left.t_s - right.t_s, 0.35 * 0.9, 1e-9);
  EXPECT_NEAR(impacts[398].t_s - right.t_s, 0.9, 1e-9);
  std::filesystem::remove_all(dir);
}

TEST(WiperRun, SameScenarioSameBytes) {
  const auto first = fresh_directory("run-a"), second = fresh_directory("run-b");
  run_bundled("wiper_chapter7_closed_loop", first);
  run_bundled("wiper_chapter7_closed_loop", second);
  for (const char* file : {"impacts.csv", "summary.json", "scenario.yaml"})
    EXPECT_EQ(read_text(first / file), read_text(second / file)) << file;
  std::filesystem::remove_all(first);
  std::filesystem::remove_all(second);
}

// theta = 20 deg, A = 9 deg, omega = 8.479 rad/s on the map: the flights shrink
// toward zero (a Zeno sequence into the vertex). The run must end, lost, at
// once, not grow without bound inside one tick.
TEST(WiperRun, ChatterToRestIsALossNotAHang) {
  const auto dir = fresh_directory("run-zeno");
  const CommandResult result = run_wiper("run " + bundled("wiper_period_one_open_loop") +
                                         " --set plant.theta_deg=20 --set controller.parameters.omega_radps=8.479"
                                         " --set controller.parameters.amplitude_deg=9 --out " + dir.string());
  EXPECT_EQ(result.exit_code, 3) << result.out << result.err;
  const json summary = json::parse(read_text(dir / "summary.json"));
  EXPECT_NE(summary["reason"].get<std::string>().find("chattered to rest"), std::string::npos) << summary["reason"];
  EXPECT_LT(summary["true_impacts"].get<int>(), 1000);
  std::filesystem::remove_all(dir);
}

TEST(WiperRun, ALostPuckEndsWithExitCodeThreeAndKeepsTheRecord) {
  const auto dir = fresh_directory("run-lost");
  // With 0.9 m arms the orbit's impacts, 0.97 m out, fly over their ends.
  const CommandResult result = run_wiper("run " + bundled("wiper_chapter7_closed_loop") +
                                         " --set plant.arm_length_m=0.9 --out " + dir.string());
  EXPECT_EQ(result.exit_code, 3) << result.out << result.err;
  const json summary = json::parse(read_text(dir / "summary.json"));
  EXPECT_EQ(summary["outcome"], "lost");
  EXPECT_NE(summary["reason"].get<std::string>().find("over the end"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "impacts.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "scenario.yaml"));
  std::filesystem::remove_all(dir);
}

TEST(WiperRun, AMalformedScenarioRunsNothing) {
  const auto dir = fresh_directory("run-bad");
  const std::string bad = std::string(WIPER_SOURCE_DIR) + "/tests/scenario/malformed/negative_mass.yaml";
  const CommandResult result = run_wiper("run " + bad + " --out " + dir.string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("negative_mass.yaml:3:17: plant.puck_mass_kg"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(dir));
}

}  // namespace
}  // namespace wiper::test

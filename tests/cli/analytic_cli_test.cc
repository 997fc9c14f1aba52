// The wiper program end to end: the analytic subcommands' outputs, their
// refusals of bad input (exit code 2, a message naming the parameter, its
// value and the allowed range) and the files they write.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "run_wiper.h"

namespace wiper::test {
namespace {

using nlohmann::json;

TEST(WiperCli, PrintsItsVersionAndHelp) {
  const CommandResult version = run_wiper("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("0."), std::string::npos);
  const CommandResult help = run_wiper("analytic fixed-point --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--theta-deg"), std::string::npos);
  EXPECT_NE(help.out.find("--json"), std::string::npos);
}

TEST(WiperCli, FixedPointAsJsonAtChapter7sOperatingPoint) {
  const CommandResult result =
      run_wiper("analytic fixed-point --theta-deg 40 --e 0.7 --amplitude-deg 9 --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json report = json::parse(result.out);
  EXPECT_EQ(report["verdict"], "stable");
  EXPECT_LT(report["spectral_radius"].get<double>(), 1.0);
  bool found_flight = false;
  for (const json& q : report["quantities"]) {
    if (q["name"] == "flight right -> left") {
      found_flight = true;
      EXPECT_NEAR(q["value"].get<double>(), 1.0 / 1.1, 1e-12);  // pi / omega, (6.44)
    }
  }
  EXPECT_TRUE(found_flight);
  EXPECT_EQ(report["eigenvalues"].size(), 4u);
}

// Fig. 6.8's orbit one sample of the rho grid from the arccos domain's edge
// (cos(phi_right) = 0.99987): it exists, and is stable.
TEST(WiperCli, FixedPointAtTheEdgeOfExistence) {
  const CommandResult result = run_wiper(
      "analytic fixed-point --n 2 --m 1 --theta-deg 42.5 --e 0.5 --amplitude-deg 7.35 --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json report = json::parse(result.out);
  EXPECT_EQ(report["verdict"], "stable");
  for (const json& q : report["quantities"]) {
    if (q["name"] == "rho") {
      EXPECT_NEAR(q["value"].get<double>(), 1.19458, 1e-5);
    }
    if (q["name"] == "existence limit of (6.52)") {
      EXPECT_NEAR(q["value"].get<double>(), 7.3287, 1e-4);
    }
  }
}

// The exact planar model's own fixed point: with a point puck on one pivot it
// is B~'s, with B~'s eigenvalues replaced by the exact model's.
TEST(WiperCli, PlanarFixedPointAsJson) {
  const CommandResult result = run_wiper(
      "analytic fixed-point --model planar --theta-deg 40 --e 0.7 --amplitude-deg 9 --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json report = json::parse(result.out);
  EXPECT_EQ(report["parameters"]["model"], "planar");
  EXPECT_EQ(report["verdict"], "stable");
  EXPECT_EQ(report["eigenvalues"].size(), 4u);
  double exact_r = NAN, map_r = NAN;
  for (const json& q : report["quantities"]) {
    if (q["name"] == "R at right impact, exact") exact_r = q["value"].get<double>();
    if (q["name"] == "R at right impact, B~") map_r = q["value"].get<double>();
  }
  EXPECT_NEAR(exact_r, map_r, 1e-9 * map_r);
  EXPECT_NEAR(report["spectral_radius"].get<double>(), 0.8394, 1e-3);  // B~: 0.9214
  EXPECT_EQ(report["parameters"]["jacobian"], "saltation");  // the closed form by default
  // The finite-difference Jacobian, asked for, gives the same spectrum.
  const CommandResult differences = run_wiper(
      "analytic fixed-point --model planar --theta-deg 40 --e 0.7 --amplitude-deg 9 --json "
      "--jacobian differences");
  ASSERT_EQ(differences.exit_code, 0) << differences.err;
  const json by_differences = json::parse(differences.out);
  EXPECT_EQ(by_differences["parameters"]["jacobian"], "differences");
  EXPECT_NEAR(by_differences["spectral_radius"].get<double>(), report["spectral_radius"].get<double>(), 1e-8);
}

// The exact planar model's eigenvalues against the physics plant's Floquet
// estimate (`wiper compare`, ideal mode: arms of infinite mass on their
// commands) on docs/compare.md's orbit. At the scenario's 1 ms tick they agree
// to 3e-4: the physics arms hold each tick's quadratic, so their acceleration,
// the orbit's stabilising term, is stepped by up to A omega^3 tick (0.6% of
// A omega^2). At a 0.1 ms tick the gap falls to 2e-5.
TEST(WiperCli, PlanarFixedPointMatchesThePhysicsFloquetEstimate) {
  const auto dir = fresh_directory("planar-compare");
  const CommandResult physics = run_wiper(
      "compare " + std::string(WIPER_SOURCE_DIR) +
      "/scenarios/compare_period_one_ideal.yaml --json --no-figures --set controller.tick_s=0.0001 "
      "--set stop.impacts=40 --out " + dir.string());
  ASSERT_EQ(physics.exit_code, 0) << physics.err;
  const json fit = json::parse(physics.out)["return_map"]["physics"];
  ASSERT_TRUE(fit["ok"].get<bool>()) << fit.dump();
  const CommandResult exact = run_wiper(
      "analytic fixed-point --model planar --theta-deg 40 --e 0.95 --amplitude-deg 3 "
      "--omega 6.283185307179586 --pivot-separation-m 0.1 --puck-radius-m 0.03 "
      "--arm-length-m 0.6 --json");
  ASSERT_EQ(exact.exit_code, 0) << exact.err;
  const json report = json::parse(exact.out);
  EXPECT_NEAR(report["spectral_radius"].get<double>(), fit["spectral_radius"].get<double>(), 2e-5);
  ASSERT_EQ(report["eigenvalues"].size(), 4u);
  for (const json& ours : report["eigenvalues"]) {
    double nearest = INFINITY;
    for (const json& theirs : fit["eigenvalues"])
      nearest = std::min(nearest, std::hypot(ours["re"].get<double>() - theirs["re"].get<double>(),
                                             ours["im"].get<double>() - theirs["im"].get<double>()));
    EXPECT_LT(nearest, 5e-5) << ours.dump();
  }
  std::filesystem::remove_all(dir);
}

struct Refusal {
  const char* name;
  const char* arguments;
  const char* expected_fragments[3];
};

class WiperCliRefuses : public ::testing::TestWithParam<Refusal> {};

TEST_P(WiperCliRefuses, BadInputWithExitCodeTwoAndAClearMessage) {
  const Refusal& refusal = GetParam();
  const CommandResult result = run_wiper(refusal.arguments);
  EXPECT_EQ(result.exit_code, 2) << refusal.arguments << "\n" << result.out << result.err;
  for (const char* fragment : refusal.expected_fragments) {
    if (!fragment) continue;
    EXPECT_NE(result.err.find(fragment), std::string::npos)
        << "missing '" << fragment << "' in: " << result.err;
  }
}

INSTANTIATE_TEST_SUITE_P(
    AnalyticInputs, WiperCliRefuses,
    ::testing::Values(
        Refusal{"RestitutionAboveOne", "analytic fixed-point --e 1.5 --amplitude-deg 9", {"e = 1.5", "[0, 1]", nullptr}},
        Refusal{"NegativeRestitution", "analytic fixed-point --e -0.1 --amplitude-deg 9", {"e = -0.1", "[0, 1]", nullptr}},
        Refusal{"ThetaAbove90", "analytic fixed-point --theta-deg 95 --amplitude-deg 9",
                {"theta_deg = 95 deg", "(0, 90) deg", nullptr}},
        Refusal{"ThetaZero", "analytic fixed-point --theta-deg 0 --amplitude-deg 9",
                {"theta_deg = 0 deg", "(0, 90) deg", nullptr}},
        Refusal{"NegativeGravity", "analytic fixed-point --g -1 --amplitude-deg 9", {"g = -1 m/s^2", "(0, inf)", nullptr}},
        Refusal{"ZeroGravity", "analytic fixed-point --g 0 --amplitude-deg 9", {"g = 0 m/s^2", nullptr, nullptr}},
        Refusal{"AmplitudeBelowMinimum", "analytic fixed-point --amplitude-deg 3",
                {"amplitude_deg = 3 deg", ">= 5.40", "(6.58)"}},
        Refusal{"PeriodTwoWithoutPhaseSolution", "analytic fixed-point --n 2 --m 1 --theta-deg 43 --e 0.5 --amplitude-deg 3",
                {"amplitude_deg = 3 deg", "(6.52)", nullptr}},
        Refusal{"MAboveN", "analytic fixed-point --n 1 --m 2 --amplitude-deg 9", {"n = 1", nullptr, nullptr}},
        Refusal{"PlanarBelowMinimum", "analytic fixed-point --model planar --amplitude-deg 3",
                {"amplitude_deg = 3 deg", ">= 5.40", nullptr}},
        Refusal{"PlanarNewtonFindsNoOrbit",
                "analytic fixed-point --model planar --amplitude-deg 9 --arm-length-m 0.5",
                {"amplitude_deg = 9 deg", "Newton", "over the end"}},
        Refusal{"MissingAmplitude", "analytic fixed-point", {"amplitude_deg", "missing", nullptr}},
        Refusal{"BallGivenDegrees", "analytic fixed-point --model ball --amplitude-deg 9",
                {"amplitude_deg", "--amplitude-m", nullptr}},
        Refusal{"BallBelowExistence", "analytic fixed-point --model ball --amplitude-m 0.001 --omega 30 --e 0.5",
                {"amplitude_m = 0.001 m", nullptr, nullptr}},
        Refusal{"BallRestitutionTwo", "analytic fixed-point --model ball --amplitude-m 0.01 --e 2",
                {"e = 2", "[0, 1]", nullptr}},
        Refusal{"UnknownModel", "analytic fixed-point --model wedgie --amplitude-deg 9", {"--model", nullptr, nullptr}},
        Refusal{"MisspeltOption", "analytic fixed-point --amplitude-deg 9 --theta 40", {"--theta", nullptr, nullptr}},
        Refusal{"UnknownFigure", "analytic region 6.7", {"6.7", nullptr, nullptr}},
        Refusal{"RegionRestitution", "analytic region 6.5a --e 1.2 --no-plot", {"e = 1.2", nullptr, nullptr}},
        Refusal{"ZeroReturns", "analytic iterate --amplitude-deg 9 --returns 0", {"returns = 0", nullptr, nullptr}},
        Refusal{"NegativePerturbation", "analytic iterate --amplitude-deg 9 --perturbation -1",
                {"perturbation = -1", nullptr, nullptr}}),
    [](const ::testing::TestParamInfo<Refusal>& param_info) { return std::string(param_info.param.name); });

TEST(WiperCli, RegionWritesCsvAndPlotsAndIsDeterministic) {
  const auto dir = fresh_directory("region");
  const std::string args = "analytic region 6.5a --e 0.5 --theta-step-deg 10 --samples 60 --out " +
                           dir.string() + " --json";
  const CommandResult first = run_wiper(args);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string csv = read_text(dir / "fig6_5a.csv");
  EXPECT_EQ(csv.rfind("e,theta_deg,minimum_amplitude_deg,stable_low_deg,stable_high_deg\n", 0), 0u);
  for (const char* file : {"fig6_5a.png", "fig6_5a.svg", "fig6_5a.gp"})
    EXPECT_GT(std::filesystem::file_size(dir / file), 100u) << file;
  const std::string png = read_text(dir / "fig6_5a.png");
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const CommandResult second = run_wiper(args);
  ASSERT_EQ(second.exit_code, 0);
  EXPECT_EQ(read_text(dir / "fig6_5a.csv"), csv);
  EXPECT_EQ(second.out, first.out);
  std::filesystem::remove_all(dir);
}

TEST(WiperCli, IterateConvergesAtTheRateOfTheSpectralRadius) {
  const auto dir = fresh_directory("iterate");
  const CommandResult result = run_wiper(
      "analytic iterate --amplitude-deg 9 --returns 200 --no-plot --json --out " + dir.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json report = json::parse(result.out);
  double observed = NAN, radius = NAN;
  for (const json& q : report["quantities"]) {
    if (q["name"] == "observed contraction per return") observed = q["value"];
    if (q["name"] == "spectral radius of the linearisation") radius = q["value"];
  }
  EXPECT_NEAR(observed, radius, 0.01);
  const std::string csv = read_text(dir / "impacts.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 202);  // header + returns 0..200
  std::filesystem::remove_all(dir);
}

TEST(WiperCli, AnUnstableOrbitLosesThePuckAndKeepsTheRecord) {
  const auto dir = fresh_directory("lost");
  // theta = 70 deg, e = 0.5: every amplitude is unstable (Fig. 6.5a).
  const CommandResult result = run_wiper(
      "analytic iterate --theta-deg 70 --e 0.5 --amplitude-deg 40 --perturbation 0.05 "
      "--returns 100000 --no-plot --out " + dir.string());
  EXPECT_EQ(result.exit_code, 3) << result.out << result.err;
  EXPECT_NE(result.err.find("left the map's domain"), std::string::npos) << result.err;
  const std::string csv = read_text(dir / "impacts.csv");
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 2);
  std::filesystem::remove_all(dir);
}

double quantity(const json& report, const std::string& name) {
  for (const json& q : report["quantities"])
    if (q["name"] == name) return q["value"].get<double>();
  ADD_FAILURE() << "no quantity '" << name << "'";
  return NAN;
}

// With the thesis's geometry (point puck, one pivot) the exact planar model's
// periodic orbit is the map's: at mu = 0 both see the same edge, at the same
// velocity R mu_dot. Only the rate of convergence differs.
TEST(WiperCli, ExactPlanarModelSettlesOnTheMapsOrbit) {
  const auto dir = fresh_directory("planar");
  const CommandResult result = run_wiper(
      "analytic iterate --model planar --amplitude-deg 9 --returns 400 --no-plot --json --out " +
      dir.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json report = json::parse(result.out);
  EXPECT_LT(quantity(report, "steady mismatch to the map's orbit (last quarter)"), 1e-9);
  EXPECT_NEAR(quantity(report, "steady flight time (mean of the last quarter)"), 1.0 / 1.1, 1e-9);
  EXPECT_LT(quantity(report, "final error"), 1e-9);
  std::filesystem::remove_all(dir);
}

TEST(WiperCli, ExactPlanarModelLosesAPuckThatFliesOverShortArms) {
  const auto dir = fresh_directory("planar-lost");
  // The orbit's impacts are 0.97 m from the vertex; arms of 0.5 m cannot hold it.
  const CommandResult result = run_wiper(
      "analytic iterate --model planar --amplitude-deg 9 --arm-length-m 0.5 --no-plot --out " +
      dir.string());
  EXPECT_EQ(result.exit_code, 3) << result.out << result.err;
  EXPECT_NE(result.err.find("over the end"), std::string::npos) << result.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "impacts.csv"));
  std::filesystem::remove_all(dir);
}

TEST(WiperCli, AnUnwritableOutputDirectoryIsAClearError) {
  const CommandResult result =
      run_wiper("analytic iterate --amplitude-deg 9 --no-plot --out /proc/wiper-cannot-write");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("/proc/wiper-cannot-write"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace wiper::test

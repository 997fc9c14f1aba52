// The plugins of examples/, built against this build's SDK target exactly as
// a user builds them against the installed SDK (examples/CMakeLists.txt),
// selected by name through WIPER_PLUGIN_PATH, run on their scenario files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "run_wiper.h"

namespace wiper::test {
namespace {

nlohmann::json run_example(const std::string& example) {
  const auto dir = fresh_directory("example-" + example);
  ::setenv("WIPER_PLUGIN_PATH", WIPER_EXAMPLES_DIR, 1);
  const std::string scenario = std::string(WIPER_SOURCE_DIR) + "/examples/" + example + "/" + example + ".yaml";
  const CommandResult result = run_wiper("run " + scenario + " --out " + dir.string());
  ::unsetenv("WIPER_PLUGIN_PATH");
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
  const auto summary = nlohmann::json::parse(read_text(dir / "summary.json"));
  std::filesystem::remove_all(dir);
  return summary;
}

// Flights of 2 pi / omega = 0.314 s once locked.
TEST(Examples, ThePhaseLockedSinusoidLocksTheBallsFlights) {
  const auto summary = run_example("phase_locked_sinusoid");
  EXPECT_EQ(summary["outcome"], "stabilised");
  EXPECT_EQ(summary["true_impacts"], 150);
  EXPECT_NEAR(summary["steady_state"]["flight_mean_s"].get<double>(), 2 * M_PI / 20, 2e-3);
}

// As the built-in blind_mirror on scenarios/ball_blind_mirror.yaml: flights of 2 v_ref / g = 1 s.
TEST(Examples, TheUsersBlindMirrorBringsTheBallToTheReferenceEnergy) {
  const auto summary = run_example("blind_mirror");
  EXPECT_EQ(summary["outcome"], "stabilised");
  EXPECT_EQ(summary["true_impacts"], 60);
  EXPECT_NEAR(summary["steady_state"]["flight_mean_s"].get<double>(), 1.0, 2e-3);
  EXPECT_EQ(summary["clamped_commands"], 0);
}

}  // namespace
}  // namespace wiper::test

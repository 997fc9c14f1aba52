// `wiper control` and `wiper validate` end to end.

#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "run_wiper.h"

namespace wiper::test {
namespace {

using nlohmann::json;

TEST(WiperControlCli, ListsEveryBuiltInWithItsParameters) {
  const CommandResult result = run_wiper("control list --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json list = json::parse(result.out);
  std::vector<std::string> names;
  for (const json& c : list) names.push_back(c["name"]);
  for (const char* expected : {"sinusoidal", "deadbeat", "deadbeat_integral", "blind_mirror",
                               "square_wedge_phase", "wiper_feedback", "wiper_mirror"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
}

// Fig. 7.1's period-one stretch is tracked to well under a millisecond.
TEST(WiperControlCli, Figure71WritesTheFlightsAndTracksThePeriodOne) {
  const auto dir = fresh_directory("fig71");
  const CommandResult result = run_wiper("control figure 7.1 --no-plot --json --out " + dir.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json report = json::parse(result.out);
  bool found = false;
  for (const json& q : report["quantities"]) {
    if (q["name"].get<std::string>().rfind("quoted: RMS flight error, impacts 2-", 0) == 0) {
      found = true;
      EXPECT_LT(q["value"].get<double>(), 1e-3);
    }
  }
  EXPECT_TRUE(found);
  const std::string csv = read_text(dir / "fig7_1.csv");
  EXPECT_EQ(csv.rfind("variant,k,arm,t_s,flight_s,reference_s\n", 0), 0u);
  std::filesystem::remove_all(dir);
}

TEST(WiperControlCli, ValidateAcceptsTheValidScenariosAndRefusesABadOne) {
  const std::string valid = std::string(WIPER_SOURCE_DIR) + "/tests/scenario/valid/wiper_period_one.yaml";
  const CommandResult ok = run_wiper("validate " + valid);
  EXPECT_EQ(ok.exit_code, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find(": ok"), std::string::npos);
  const std::string bad = std::string(WIPER_SOURCE_DIR) + "/tests/scenario/malformed/negative_mass.yaml";
  const CommandResult refused = run_wiper("validate " + bad);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE((refused.out + refused.err).find("plant.puck_mass_kg"), std::string::npos) << refused.out;
}

}  // namespace
}  // namespace wiper::test

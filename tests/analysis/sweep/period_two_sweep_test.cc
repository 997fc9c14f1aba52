// A period-two stability map end to end, small: cells around the lab's point
// (43 deg, 7.45 deg, e = 0.5) on the map B~, each started on its own (2, 1)
// orbit with the arms phased for it (derive: orbit_phases) and its impacts
// put 0.80 m from the vertex. Inside Fig. 6.8's region every cell must settle
// on its orbit; a cell below the orbit's minimum amplitude is refused.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "analysis/sweep/sweep_files.h"
#include "cli/run_wiper.h"

namespace wiper::test {
namespace {

TEST(PeriodTwoSweep, CellsInsideTheRegionSettleOnTheirOwnOrbits) {
  sweep::test::TempDir dir("period-two");
  const std::string sweep =
      dir.write("s.yaml", "base: " WIPER_SOURCE_DIR "/scenarios/wiper_period_two_open_loop.yaml\n"
                          "grid: {plant.theta_deg: [42.5, 43, 43.5], controller.parameters.amplitude_deg: [7.2, 7.6, 7.8]}\n"
                          "derive: {omega_for_impact_distance_m: 0.8, orbit_phases: true}\n"
                          "map: {analytic: period-two, orbit_tolerance: 0.002}\n")
          .string();
  const std::string out = (dir.path() / "out").string();
  const CommandResult run = run_wiper("sweep " + sweep + " --out " + out + " --jobs 2 --no-plot --json");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const auto report = nlohmann::json::parse(run.out);
  const auto& agreement = report["merge"]["map"]["agreement"];
  EXPECT_EQ(agreement["compared"], 9);
  EXPECT_EQ(agreement["agree"], 9) << agreement.dump(2);
  const std::string csv = read_text(dir.path() / "out" / "map.csv");
  int on_orbit = 0, refused = 0;
  for (std::size_t at = 0; (at = csv.find("on-orbit", at)) != std::string::npos; ++at) ++on_orbit;
  for (std::size_t at = 0; (at = csv.find("refused", at)) != std::string::npos; ++at) ++refused;
  std::printf("[measured] %d cells on their orbit, %d refused\n", on_orbit, refused);
  EXPECT_EQ(on_orbit, 6);  // 7.6 and 7.8 deg at each theta
  EXPECT_EQ(refused, 3);   // 7.2 deg: below the minimum at each theta
}

}  // namespace
}  // namespace wiper::test

// `wiper compare` end to end on its bundled scenario: the ideal physics mode
// against the exact planar model (round-off) and the map B~ (a model error).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_directory_reading.h"
#include "run_wiper.h"

namespace wiper::test {
namespace {

using nlohmann::json;

TEST(WiperCompare, IdealPhysicsIsTheExactPlanarModelAndNotTheMap) {
  const auto dir = fresh_directory("compare");
  const CommandResult result = run_wiper("compare " + bundled("compare_period_one_ideal") + " --no-figures --json --out " +
                                         dir.string());
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  const json report = json::parse(result.out);
  EXPECT_EQ(report, json::parse(read_text(dir / "compare.json")));
  const json& planar = report["one_step"]["exact_planar"];
  const json& map = report["one_step"]["map"];
  EXPECT_EQ(planar["failed"].get<int>(), 0);
  EXPECT_GE(planar["predicted"].get<int>(), 190);
  for (const char* figure : {"time_s", "position_m", "velocity_before_mps", "velocity_after_mps"})
    EXPECT_LT(planar[figure]["max_relative"].get<double>(), 1e-10) << figure;
  // The map's one-step time error is a real model error, orders of magnitude above round-off.
  EXPECT_GT(map["time_s"]["max_relative"].get<double>(), 1e-4);
  EXPECT_TRUE(std::filesystem::exists(dir / "compare.csv"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace wiper::test

// `wiper sweep` end to end on a small map sweep: the same sweep.csv with one
// or two jobs, a restart that skips finished cells, shards merged by
// `wiper sweep merge`, a killed sweep resumed, and refusals with exit code 2.
#include <gtest/gtest.h>

#include <csignal>
#include <thread>

#include "analysis/sweep/sweep_files.h"
#include "cli/run_wiper.h"

namespace wiper::test {
namespace {

const char* kSweep =
    "base: base.yaml\n"
    "grid: {plant.theta_deg: [36, 40, 44], controller.parameters.amplitude_deg: [2, 12]}\n"
    "derive: {omega_for_impact_distance_m: 0.7}\n"
    "map: {analytic: period-one}\n";

struct Dir {
  sweep::test::TempDir dir;
  std::string sweep;
  explicit Dir(const std::string& tag, const char* text = kSweep) : dir(tag) {
    dir.write("base.yaml", sweep::test::kMapBase);
    sweep = dir.write("s.yaml", text).string();
  }
  std::string out(const std::string& name) const { return (dir.path() / name).string(); }
};

TEST(SweepCli, JobsChangeNothingAndRestartSkips) {
  const Dir d("cli-jobs");
  const CommandResult one = run_wiper("sweep " + d.sweep + " --out " + d.out("one") + " --jobs 1");
  ASSERT_EQ(one.exit_code, 0) << one.out << one.err;
  EXPECT_NE(one.out.find("6 cells; 0 already finished, ran 6"), std::string::npos) << one.out;
  EXPECT_NE(one.out.find("merged 6 of 6 cells"), std::string::npos) << one.out;
  EXPECT_NE(one.out.find("agreement with the analytic region"), std::string::npos) << one.out;
  EXPECT_TRUE(one.err.empty()) << one.err;  // not a terminal: no progress bar
  const CommandResult two = run_wiper("sweep " + d.sweep + " --out " + d.out("two") + " --jobs 2 --no-plot");
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(read_text(d.dir.path() / "one" / "sweep.csv"), read_text(d.dir.path() / "two" / "sweep.csv"));
  EXPECT_EQ(read_text(d.dir.path() / "one" / "map.csv"), read_text(d.dir.path() / "two" / "map.csv"));
  EXPECT_TRUE(std::filesystem::exists(d.dir.path() / "one" / "stability_map.png"));
  EXPECT_TRUE(std::filesystem::exists(d.dir.path() / "one" / "stability_map.svg"));
  // 2 deg is below the orbit's minimum at every theta here: refused cells.
  EXPECT_NE(read_text(d.dir.path() / "one" / "sweep.csv").find("refused"), std::string::npos);
  const CommandResult again = run_wiper("sweep " + d.sweep + " --out " + d.out("one") + " --jobs 2");
  EXPECT_NE(again.out.find("6 already finished, ran 0"), std::string::npos) << again.out;
}

TEST(SweepCli, ShardsThenMerge) {
  const Dir d("cli-shards");
  ASSERT_EQ(run_wiper("sweep " + d.sweep + " --out " + d.out("whole") + " --no-plot").exit_code, 0);
  for (int i = 1; i <= 3; ++i) {
    const CommandResult shard =
        run_wiper("sweep " + d.sweep + " --out " + d.out("sharded") + " --shard " + std::to_string(i) + "/3");
    ASSERT_EQ(shard.exit_code, 0) << shard.err;
    EXPECT_NE(shard.out.find("shard " + std::to_string(i) + "/3 has 2"), std::string::npos) << shard.out;
    EXPECT_NE(shard.out.find("wiper sweep merge"), std::string::npos);
  }
  EXPECT_FALSE(std::filesystem::exists(d.dir.path() / "sharded" / "sweep.csv"));  // shards do not merge
  const CommandResult merged = run_wiper("sweep merge " + d.sweep + " --out " + d.out("sharded") + " --no-plot");
  ASSERT_EQ(merged.exit_code, 0) << merged.out << merged.err;
  EXPECT_EQ(read_text(d.dir.path() / "sharded" / "sweep.csv"), read_text(d.dir.path() / "whole" / "sweep.csv"));
  // An incomplete merge says what is missing and fails.
  std::filesystem::remove(d.dir.path() / "sharded" / "cells" / "3.json");
  const CommandResult partial = run_wiper("sweep merge " + d.sweep + " --out " + d.out("sharded") + " --no-plot");
  EXPECT_EQ(partial.exit_code, 1);
  EXPECT_NE(partial.out.find("missing 1 cells, the first 3"), std::string::npos) << partial.out;
}

TEST(SweepCli, KilledSweepResumesToTheSameBytes) {
  const Dir d("cli-kill",
              "base: base.yaml\n"
              "grid: {plant.theta_deg: {from: 36, to: 44, count: 5}, "
              "controller.parameters.amplitude_deg: {from: 11, to: 13.5, count: 6}}\n"
              "set: {stop.impacts: 100}\n");
  ASSERT_EQ(run_wiper("sweep " + d.sweep + " --out " + d.out("whole") + " --no-plot").exit_code, 0);
  // SIGKILL the sweep once three cells are written: its children die with it.
  const std::string cells = d.out("killed") + "/cells";
  const std::string script = std::string(WIPER_EXECUTABLE) + " sweep " + d.sweep + " --out " + d.out("killed") +
                             " --jobs 2 --no-plot > /dev/null 2>&1 & pid=$!; "
                             "while [ $(ls " + cells + "/*.json 2>/dev/null | wc -l) -lt 3 ]; do sleep 0.005; done; "
                             "kill -KILL $pid; wait $pid";
  EXPECT_NE(std::system(("bash -c '" + script + "'").c_str()), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  int left = 0;
  for (const auto& entry : std::filesystem::directory_iterator(cells)) left += entry.path().extension() == ".json";
  EXPECT_LT(left, 30);
  const CommandResult resumed = run_wiper("sweep " + d.sweep + " --out " + d.out("killed") + " --no-plot");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find(std::to_string(left) + " already finished, ran " + std::to_string(30 - left)),
            std::string::npos)
      << resumed.out;
  EXPECT_EQ(read_text(d.dir.path() / "killed" / "sweep.csv"), read_text(d.dir.path() / "whole" / "sweep.csv"));
}

TEST(SweepCli, RefusalsExitWithTwo) {
  const Dir d("cli-refuse", "base: base.yaml\ngrid:\n  plant.theta_deg: [40, 95]\n");
  const CommandResult bad = run_wiper("sweep " + d.sweep);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("s.yaml:3:"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("plant.theta_deg: 95 is out of range"), std::string::npos) << bad.err;
  const Dir ok("cli-shard");
  EXPECT_EQ(run_wiper("sweep " + ok.sweep + " --shard 4/3").exit_code, 2);
  const CommandResult cell = run_wiper("sweep " + ok.sweep + " --cell 5");
  EXPECT_EQ(cell.exit_code, 0);
  EXPECT_NE(cell.out.find("theta_deg: 44"), std::string::npos) << cell.out;
  EXPECT_NE(cell.out.find("amplitude_deg: 12"), std::string::npos) << cell.out;
}

}  // namespace
}  // namespace wiper::test

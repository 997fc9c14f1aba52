// The GNU parallel recipe (scripts/sweep_parallel.sh): shards run side by
// side into one directory and merged give the unsharded sweep's bytes.
#include <gtest/gtest.h>

#include "analysis/sweep/sweep_files.h"
#include "cli/run_wiper.h"

namespace wiper::test {
namespace {

TEST(GnuParallel, ShardedSweepMergesToTheSameBytes) {
  if (std::system("command -v parallel > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "GNU parallel is not installed (scripts/setup.sh installs it)";
  const sweep::test::TempDir dir("parallel");
  dir.write("base.yaml", sweep::test::kMapBase);
  const auto sweep = dir.write("s.yaml",
                               "base: base.yaml\n"
                               "grid: {plant.theta_deg: [36, 40, 44], controller.parameters.amplitude_deg: [11, 13]}\n"
                               "map: {analytic: period-one}\n");
  const auto whole = dir.path() / "whole", sharded = dir.path() / "sharded";
  ASSERT_EQ(run_wiper("sweep " + sweep.string() + " --out " + whole.string() + " --no-plot").exit_code, 0);
  const std::string recipe = std::string(WIPER_SOURCE_DIR) + "/scripts/sweep_parallel.sh " + sweep.string() + " " +
                             sharded.string() + " 3 " + WIPER_EXECUTABLE + " > " + (dir.path() / "log").string() +
                             " 2>&1";
  ASSERT_EQ(std::system(recipe.c_str()), 0) << sweep::test::read_file(dir.path() / "log");
  EXPECT_EQ(read_text(sharded / "sweep.csv"), read_text(whole / "sweep.csv"));
  EXPECT_EQ(read_text(sharded / "map.csv"), read_text(whole / "map.csv"));
  EXPECT_TRUE(std::filesystem::exists(sharded / "stability_map.png"));
  int cells = 0;
  for (const auto& entry : std::filesystem::directory_iterator(sharded / "cells"))
    cells += entry.path().extension() == ".json";
  EXPECT_EQ(cells, 6);  // each cell once
}

}  // namespace
}  // namespace wiper::test

// `wiper sweep --refine` end to end on a small map sweep: the refined cells
// are the fine grid's (same records), the boundary is the whole fine grid's,
// shards run level by level and merge to the same bytes, and a refinement
// killed with SIGKILL mid-level resumes to the bytes of an uninterrupted run.
#include <gtest/gtest.h>

#include <thread>

#include "analysis/sweep/sweep_files.h"
#include "cli/run_wiper.h"

namespace wiper::test {
namespace {

namespace fs = std::filesystem;

// Across the existence limit and the stable region's lower edge (e = 0.5).
std::string sweep_text(int theta_count, int amplitude_count) {
  return "base: base.yaml\n"
         "grid:\n"
         "  plant.theta_deg: {from: 36, to: 44, count: " + std::to_string(theta_count) + "}\n"
         "  controller.parameters.amplitude_deg: {from: 6, to: 12, count: " + std::to_string(amplitude_count) + "}\n"
         "derive: {omega_for_impact_distance_m: 0.7}\n"
         "map: {analytic: period-one}\n";
}

struct Dir {
  sweep::test::TempDir dir;
  std::string coarse, fine;
  explicit Dir(const std::string& tag) : dir(tag) {
    dir.write("base.yaml", sweep::test::kMapBase);
    coarse = dir.write("coarse.yaml", sweep_text(3, 4)).string();
    fine = dir.write("fine.yaml", sweep_text(9, 13)).string();  // two halvings of coarse.yaml
  }
  fs::path out(const std::string& name) const { return dir.path() / name; }
};

int json_files(const fs::path& cells) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(cells)) count += entry.path().extension() == ".json";
  return count;
}

const char* kMerged[] = {"sweep.csv", "sweep.json", "map.csv", "refinement.csv", "boundary.csv"};

TEST(RefinedSweepCli, SameBoundaryAsTheWholeFineGrid) {
  const Dir d("refine-boundary");
  const CommandResult refined =
      run_wiper("sweep " + d.coarse + " --refine 2 --out " + d.out("refined").string() + " --jobs 2");
  ASSERT_EQ(refined.exit_code, 0) << refined.out << refined.err;
  EXPECT_NE(refined.out.find("refined 2 levels"), std::string::npos) << refined.out;
  EXPECT_TRUE(fs::exists(d.out("refined") / "refined_map.png"));
  const CommandResult whole =
      run_wiper("sweep " + d.fine + " --refine 0 --out " + d.out("whole").string() + " --jobs 2 --no-plot");
  ASSERT_EQ(whole.exit_code, 0) << whole.out << whole.err;
  const std::string boundary = read_text(d.out("refined") / "boundary.csv");
  EXPECT_GT(std::count(boundary.begin(), boundary.end(), '\n'), 5);  // a header and the squares
  EXPECT_EQ(boundary, read_text(d.out("whole") / "boundary.csv"));
  // Each refined cell is the fine grid's cell, byte for byte.
  const int cells = json_files(d.out("refined") / "cells");
  EXPECT_LT(cells, 9 * 13);
  for (const auto& entry : fs::directory_iterator(d.out("refined") / "cells"))
    EXPECT_EQ(read_text(entry.path()), read_text(d.out("whole") / "cells" / entry.path().filename()))
        << entry.path().filename();
  // --refine 0 is the plain sweep.
  ASSERT_EQ(run_wiper("sweep " + d.fine + " --out " + d.out("plain").string() + " --jobs 2 --no-plot").exit_code, 0);
  EXPECT_EQ(read_text(d.out("plain") / "sweep.csv"), read_text(d.out("whole") / "sweep.csv"));
}

TEST(RefinedSweepCli, ShardsRunLevelByLevelAndMergeToTheSameBytes) {
  const Dir d("refine-shards");
  ASSERT_EQ(run_wiper("sweep " + d.coarse + " --refine 2 --out " + d.out("whole").string() + " --no-plot").exit_code,
            0);
  const std::string shard = "sweep " + d.coarse + " --refine 2 --out " + d.out("sharded").string() + " --jobs 1 --shard ";
  // The first pass of shard 1 stops after level 0: shard 2's cells are not there.
  const CommandResult first = run_wiper(shard + "1/2");
  EXPECT_EQ(first.exit_code, 1);
  EXPECT_NE(first.out.find("level 0 of 2"), std::string::npos) << first.out;
  for (int pass = 0, done = 0; pass < 4 && done < 2; ++pass) {
    done = 0;
    for (const char* which : {"2/2", "1/2"}) done += run_wiper(shard + which).exit_code == 0;
  }
  const CommandResult merged =
      run_wiper("sweep merge " + d.coarse + " --refine 2 --out " + d.out("sharded").string() + " --no-plot");
  ASSERT_EQ(merged.exit_code, 0) << merged.out;
  for (const char* file : kMerged) EXPECT_EQ(read_text(d.out("sharded") / file), read_text(d.out("whole") / file)) << file;
}

TEST(RefinedSweepCli, KilledMidRefinementResumesToTheSameBytes) {
  const Dir d("refine-kill");
  ASSERT_EQ(run_wiper("sweep " + d.coarse + " --refine 2 --out " + d.out("whole").string() + " --no-plot").exit_code,
            0);
  const int level0 = 3 * 4;
  // SIGKILL once level 0 is written and the first refined cells are: mid-refinement.
  const std::string cells = d.out("killed").string() + "/cells";
  const std::string script = std::string(WIPER_EXECUTABLE) + " sweep " + d.coarse + " --refine 2 --out " +
                             d.out("killed").string() + " --jobs 2 --no-plot > /dev/null 2>&1 & pid=$!; "
                             "while [ $(ls " + cells + "/*.json 2>/dev/null | wc -l) -lt " +
                             std::to_string(level0 + 3) + " ]; do sleep 0.005; done; kill -KILL $pid; wait $pid";
  EXPECT_NE(std::system(("bash -c '" + script + "'").c_str()), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const int left = json_files(cells);
  const int total = json_files(d.out("whole") / "cells");
  EXPECT_GE(left, level0 + 3);
  EXPECT_LT(left, total);
  const CommandResult resumed = run_wiper("sweep " + d.coarse + " --refine 2 --out " + d.out("killed").string() +
                                          " --no-plot");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out << resumed.err;
  EXPECT_NE(resumed.out.find(std::to_string(left) + " already finished, ran " + std::to_string(total - left)),
            std::string::npos)
      << resumed.out;
  for (const char* file : kMerged) EXPECT_EQ(read_text(d.out("killed") / file), read_text(d.out("whole") / file)) << file;
}

}  // namespace
}  // namespace wiper::test

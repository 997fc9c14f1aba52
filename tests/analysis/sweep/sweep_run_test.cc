// Running a sweep: the same merged bytes whatever --jobs and however the
// cells were sharded, restarted or interrupted; finished cells are skipped.
#include "analysis/sweep/sweep_run.h"

#include <gtest/gtest.h>

#include <csignal>

#include "analysis/sweep/cell_store.h"
#include "analysis/sweep/sweep_merge.h"
#include "sweep_files.h"

namespace wiper::sweep {
namespace {

const char* kSweep =
    "base: base.yaml\n"
    "grid: {plant.theta_deg: [38, 40, 42], controller.parameters.amplitude_deg: [11, 12, 13]}\n"
    "map: {analytic: period-one}\n";

// Deterministic stand-in for a run: figures computed from the cell's values.
CellResult fake_run(const PlannedCell& cell) {
  CellResult c = unrun_cell(cell, "completed", "");
  c.verdict = cell.index % 3 == 0 ? "lost" : "stabilised";
  c.true_impacts = 20 + cell.index;
  c.steady.flight_mean_s = 0.5 + 0.001 * cell.index;
  return c;
}

struct Fixture {
  test::TempDir dir;
  SweepSpec spec;
  std::vector<PlannedCell> plan;
  explicit Fixture(const std::string& tag) : dir(tag) {
    dir.write("base.yaml", test::kMapBase);
    spec = load_sweep(dir.write("s.yaml", kSweep));
    plan = plan_cells(spec);
  }
  SweepRunStats run(const std::filesystem::path& out, int jobs, Shard shard = {}, CellRunner runner = fake_run) {
    SweepRunOptions options;
    options.out_dir = out;
    options.jobs = jobs;
    options.shard = shard;
    options.runner = std::move(runner);
    return run_sweep(plan, options);
  }
  std::string merged(const std::filesystem::path& out, std::vector<std::filesystem::path> from = {}) {
    const MergeReport report = merge_sweep(spec, plan, from, out, false);
    EXPECT_TRUE(report.missing.empty());
    return test::read_file(out / "sweep.csv") + test::read_file(out / "sweep.json") + test::read_file(out / "map.csv");
  }
};

TEST(SweepRun, SameBytesWithOneOrTwoJobs) {
  Fixture f("run-jobs");
  const SweepRunStats one = f.run(f.dir.path() / "one", 1);
  EXPECT_EQ(one.ran, 9);
  EXPECT_EQ(f.run(f.dir.path() / "two", 2).ran, 9);
  EXPECT_EQ(f.merged(f.dir.path() / "one"), f.merged(f.dir.path() / "two"));
  const std::string csv = test::read_file(f.dir.path() / "one" / "sweep.csv");
  EXPECT_NE(csv.find("\n8,"), std::string::npos);  // sorted by index, the last row last
  EXPECT_LT(csv.find("\n2,"), csv.find("\n3,"));
}

TEST(SweepRun, RestartSkipsFinishedCellsAndRunsTheLostOnes) {
  Fixture f("run-restart");
  const auto out = f.dir.path() / "out";
  f.run(out, 2);
  const std::string complete = f.merged(out);
  // A killed sweep: some cells never written, one left as a partial file.
  std::filesystem::remove(cell_path(out, 4));
  std::filesystem::remove(cell_path(out, 7));
  std::filesystem::rename(cell_path(out, 8), cell_path(out, 8).string() + ".partial");
  const SweepRunStats again = f.run(out, 2);
  EXPECT_EQ(again.already_done, 6);
  EXPECT_EQ(again.ran, 3);
  EXPECT_EQ(f.merged(out), complete);
  EXPECT_EQ(f.run(out, 2).ran, 0);  // nothing left to do
}

TEST(SweepRun, ShardsCoverEveryCellOnce) {
  Fixture f("run-shards");
  f.run(f.dir.path() / "whole", 1);
  int ran = 0;
  for (int i = 1; i <= 4; ++i) {
    const SweepRunStats stats = f.run(f.dir.path() / ("shard" + std::to_string(i)), 1, {i, 4});
    EXPECT_EQ(stats.in_shard, i == 1 ? 3 : 2);
    ran += stats.ran;
  }
  EXPECT_EQ(ran, 9);
  // Shards run in separate directories, merged through --from.
  const std::string whole = f.merged(f.dir.path() / "whole");
  EXPECT_EQ(f.merged(f.dir.path() / "shard1", {f.dir.path() / "shard2", f.dir.path() / "shard3", f.dir.path() / "shard4"}),
            whole);
}

TEST(SweepRun, CrashedCellIsRecordedAndKilledCellIsNot) {
  Fixture f("run-crash");
  const auto out = f.dir.path() / "out";
  const SweepRunStats stats = f.run(out, 2, {}, [](const PlannedCell& cell) {
    if (cell.index == 2) std::abort();
    if (cell.index == 5) std::raise(SIGKILL);  // killed from outside: run again next time
    return fake_run(cell);
  });
  EXPECT_EQ(stats.ran, 7);
  EXPECT_EQ(stats.crashed, 1);
  EXPECT_EQ(stats.unfinished, 1);
  const auto crashed = read_cell(out, 2);
  ASSERT_TRUE(crashed);
  EXPECT_EQ(crashed->verdict, "crashed");
  EXPECT_NE(crashed->reason.find("signal 6"), std::string::npos);
  EXPECT_FALSE(read_cell(out, 5));
  const MergeReport report = merge_sweep(f.spec, f.plan, {}, out, false);
  EXPECT_EQ(report.missing, std::vector<int>{5});
}

TEST(SweepRun, RealRunsOnTheMapAreRepeatable) {
  Fixture f("run-real");
  const SweepRunStats one = f.run(f.dir.path() / "one", 1, {}, run_cell);
  const SweepRunStats two = f.run(f.dir.path() / "two", 2, {}, run_cell);
  EXPECT_EQ(one.ran + two.ran, 18);
  EXPECT_EQ(f.merged(f.dir.path() / "one"), f.merged(f.dir.path() / "two"));
  // 40 deg, 12 deg is inside Fig. 6.5(a)'s region at e = 0.5: after 20
  // impacts from 2% off, the flights are the orbit's to 1%.
  const auto cell = read_cell(f.dir.path() / "one", 4);
  ASSERT_TRUE(cell);
  EXPECT_EQ(cell->outcome, "completed") << cell->reason;
  EXPECT_EQ(cell->true_impacts, 20);
  EXPECT_NEAR(cell->steady.flight_mean_s / cell->steady.predicted_flight_s, 1.0, 0.01);
}

}  // namespace
}  // namespace wiper::sweep

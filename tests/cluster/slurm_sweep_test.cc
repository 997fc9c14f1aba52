// scripts/sweep_slurm.sh on a real Slurm: a one-node cluster on the loopback
// (scripts/local_slurm.sh, configuration scripts/cluster/slurm.conf.in), the
// packages installed through the project's setup script. A 4-task array of
// sweeps/fig_6_5_map.yaml and its merge, submitted as a job that depends on
// the array, must give the bytes of a local run; the daemons the test started
// are stopped by their process ids, whatever happened.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "analysis/sweep/sweep_files.h"
#include "cli/run_wiper.h"

namespace wiper::test {
namespace {

namespace fs = std::filesystem;

struct Shell {
  int status = -1;
  std::string out;
};

Shell shell(const std::string& command) {
  Shell result;
  std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  std::size_t count;
  while ((count = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.out.append(buffer, count);
  const int status = ::pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

const std::string kSource = WIPER_SOURCE_DIR;

class SlurmCluster : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_directory("slurm");
    fs::create_directories(dir_);
    const Shell setup = shell(kSource + "/scripts/setup.sh cluster");
    ASSERT_EQ(setup.status, 0) << "scripts/setup.sh cluster:\n" << setup.out;
    const Shell start = shell(kSource + "/scripts/local_slurm.sh start " + (dir_ / "cluster").string());
    started_ = true;
    ASSERT_EQ(start.status, 0) << start.out << sweep::test::read_file(dir_ / "cluster" / "slurmctld.log");
    ::setenv("SLURM_CONF", (dir_ / "cluster" / "slurm.conf").c_str(), 1);
  }
  void TearDown() override {
    if (started_) {
      const Shell stop = shell(kSource + "/scripts/local_slurm.sh stop " + (dir_ / "cluster").string());
      EXPECT_EQ(stop.status, 0) << stop.out;
      EXPECT_FALSE(fs::exists(dir_ / "cluster" / "pids"));
    }
    if (!HasFailure()) fs::remove_all(dir_);
  }

  // sbatch --parsable: the job's id.
  std::string submit(const std::string& arguments) {
    const Shell sbatch = shell("cd " + kSource + " && WIPER=" + WIPER_EXECUTABLE + " sbatch --parsable --output=" +
                               (dir_ / "cluster" / "logs" / "%j_%a.log").string() + " " + arguments);
    EXPECT_EQ(sbatch.status, 0) << sbatch.out;
    return trimmed(sbatch.out);
  }

  // Waits until the job has left the queue; its final state.
  std::string wait_for(const std::string& job) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(10);
    while (std::chrono::steady_clock::now() < deadline) {
      if (trimmed(shell("squeue -h -j " + job + " -o %i").out).empty()) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    const Shell state = shell("scontrol -o show job " + job + " | sed -n 's/.*JobState=\\([A-Z_]*\\).*/\\1/p'");
    return trimmed(state.out);
  }

  fs::path dir_;
  bool started_ = false;
};

TEST_F(SlurmCluster, ShardedArrayAndDependentMergeGiveTheLocalBytes) {
  const std::string sweep = kSource + "/sweeps/fig_6_5_map.yaml";
  const fs::path local = dir_ / "local", cluster = dir_ / "slurm";
  ASSERT_EQ(run_wiper("sweep " + sweep + " --out " + local.string() + " --no-plot --jobs 2").exit_code, 0);

  // The script's own #SBATCH lines ask for 4 cores a task: this node has fewer.
  const std::string array = submit("--array=1-4 --cpus-per-task=1 scripts/sweep_slurm.sh " + sweep + " " +
                                   cluster.string());
  ASSERT_FALSE(array.empty());
  const std::string merge = submit("--dependency=afterok:" + array + " --wrap '" + WIPER_EXECUTABLE +
                                   " sweep merge " + sweep + " --out " + cluster.string() + " --no-plot'");
  ASSERT_FALSE(merge.empty());
  EXPECT_EQ(wait_for(merge), "COMPLETED") << shell("cat " + (dir_ / "cluster" / "logs").string() + "/*").out;
  for (int task = 1; task <= 4; ++task) {
    const std::string state = trimmed(shell("scontrol -o show job " + array + "_" + std::to_string(task) +
                                            " | sed -n 's/.*JobState=\\([A-Z_]*\\).*/\\1/p'").out);
    EXPECT_EQ(state, "COMPLETED") << "array task " << task;
  }
  for (const char* file : {"sweep.csv", "sweep.json", "map.csv"})
    EXPECT_EQ(read_text(cluster / file), read_text(local / file)) << file;
  int cells = 0;
  for (const auto& entry : fs::directory_iterator(cluster / "cells")) cells += entry.path().extension() == ".json";
  EXPECT_EQ(cells, 399);  // each cell once, by one of the four shards
  // Each shard ran its own quarter: a task's log names its shard.
  EXPECT_NE(shell("cat " + (dir_ / "cluster" / "logs").string() + "/*").out.find("shard 3/4 has 100"),
            std::string::npos);
}

}  // namespace
}  // namespace wiper::test

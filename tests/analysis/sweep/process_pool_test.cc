// Child processes: every task runs once, at most `jobs` at once, and a crash
// is reported as a signal.
#include "analysis/sweep/process_pool.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <map>
#include <thread>

#include "sweep_files.h"

namespace wiper::sweep {
namespace {

TEST(ProcessPool, EveryTaskOnceAndNoMoreThanJobsAtOnce) {
  const test::TempDir dir("pool");
  std::vector<int> tasks;
  for (int i = 0; i < 12; ++i) tasks.push_back(i);
  std::map<int, ChildExit> exits;
  // Each child marks itself running with a file, looks at how many are
  // running, and records that count in its exit code.
  const auto work = [&](int task) {
    const auto mark = dir.path() / ("running-" + std::to_string(task));
    dir.write(mark.filename().string(), "");
    std::this_thread::sleep_for(std::chrono::milliseconds(40));
    int running = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
      running += entry.path().filename().string().rfind("running-", 0) == 0;
    std::filesystem::remove(mark);
    return 10 + running;
  };
  run_in_children(tasks, 3, work, [&](int task, const ChildExit& exit) { exits[task] = exit; });
  ASSERT_EQ(exits.size(), 12u);
  int most = 0;
  for (const auto& [task, exit] : exits) {
    EXPECT_FALSE(exit.signalled) << task;
    EXPECT_GE(exit.code, 11) << task;
    most = std::max(most, exit.code - 10);
  }
  EXPECT_LE(most, 3);
}

TEST(ProcessPool, CrashesAndExceptionsAreReported) {
  std::map<int, ChildExit> exits;
  run_in_children(
      {0, 1, 2}, 2,
      [](int task) -> int {
        if (task == 0) std::abort();
        if (task == 1) throw std::runtime_error("broken");
        return 0;
      },
      [&](int task, const ChildExit& exit) { exits[task] = exit; });
  EXPECT_TRUE(exits[0].signalled);
  EXPECT_EQ(exits[0].signal, SIGABRT);
  EXPECT_TRUE(is_crash_signal(exits[0].signal));
  EXPECT_FALSE(exits[1].signalled);
  EXPECT_EQ(exits[1].code, 70);
  EXPECT_EQ(exits[2].code, 0);
  EXPECT_FALSE(is_crash_signal(SIGKILL));
}

}  // namespace
}  // namespace wiper::sweep

#pragma once
// Runs tasks in child processes, at most `jobs` at once. A process per task
// keeps every run self-contained (Debian's Bullet is built without
// BT_THREADSAFE, and a crash in one run cannot take the others down), and a
// killed parent takes its children with it (PR_SET_PDEATHSIG), so that a
// killed sweep loses only the tasks in flight.

#include <functional>
#include <vector>

namespace wiper::sweep {

struct ChildExit {
  bool signalled = false;  // killed by `signal`; else exited with `code`
  int code = 0, signal = 0;
};

// `work(task)` runs in the child and returns its exit code (an exception is
// printed to stderr and exits 70). `finished(task, exit)` runs in the parent,
// in completion order. Throws std::runtime_error if a process cannot be
// started, after the running ones have ended.
void run_in_children(const std::vector<int>& tasks, int jobs, const std::function<int(int task)>& work,
                     const std::function<void(int task, const ChildExit& exit)>& finished);

// A signal that means the run itself crashed (SIGSEGV, SIGABRT, SIGFPE,
// SIGBUS, SIGILL), as opposed to the process being killed from outside.
bool is_crash_signal(int signal);

}  // namespace wiper::sweep

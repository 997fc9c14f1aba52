#include "analysis/sweep/process_pool.h"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <map>
#include <stdexcept>
#include <string>

namespace wiper::sweep {

namespace {

constexpr int kUncaughtExit = 70;

[[noreturn]] void child_main(int task, pid_t parent, const std::function<int(int)>& work) {
  // Die with the parent: a killed sweep must not leave runs writing behind it.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(kUncaughtExit);  // the parent died before prctl
  int code = kUncaughtExit;
  try {
    code = work(task);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wiper: task %d: %s\n", task, e.what());
  } catch (...) {
    std::fprintf(stderr, "wiper: task %d: unknown exception\n", task);
  }
  std::fflush(stderr);
  ::_exit(code);  // no atexit handlers or destructors of the parent's objects
}

ChildExit exit_of(int status) {
  ChildExit exit;
  exit.signalled = WIFSIGNALED(status);
  exit.signal = exit.signalled ? WTERMSIG(status) : 0;
  exit.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return exit;
}

}  // namespace

bool is_crash_signal(int signal) {
  return signal == SIGSEGV || signal == SIGABRT || signal == SIGFPE || signal == SIGBUS || signal == SIGILL;
}

void run_in_children(const std::vector<int>& tasks, int jobs, const std::function<int(int)>& work,
                     const std::function<void(int, const ChildExit&)>& finished) {
  if (jobs < 1) jobs = 1;
  const pid_t parent = ::getpid();
  std::map<pid_t, int> running;
  std::size_t next = 0;
  std::string start_error;
  while (next < tasks.size() || !running.empty()) {
    while (start_error.empty() && next < tasks.size() && static_cast<int>(running.size()) < jobs) {
      std::fflush(nullptr);  // buffered output must not be written twice
      const pid_t pid = ::fork();
      if (pid < 0) {
        start_error = std::string("cannot start a process: ") + std::strerror(errno);
        break;
      }
      if (pid == 0) child_main(tasks[next], parent, work);
      running[pid] = tasks[next++];
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t done = ::waitpid(-1, &status, 0);
    if (done < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    const auto found = running.find(done);
    if (found == running.end()) continue;  // not one of ours
    const int task = found->second;
    running.erase(found);
    finished(task, exit_of(status));
  }
  if (!start_error.empty()) throw std::runtime_error(start_error);
}

}  // namespace wiper::sweep

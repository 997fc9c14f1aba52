#include "controllers/plugin_host_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "controllers/plugin_host.h"

namespace wiper::controllers {

namespace {

using Clock = std::chrono::steady_clock;

std::string exit_text(int status) {
  if (WIFSIGNALED(status)) {
    const int number = WTERMSIG(status);
    return "killed by signal " + std::to_string(number) + " (" + ::strsignal(number) + ")";
  }
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended (wait status " + std::to_string(status) + ")";
}

// Above the descriptors the child sets up (0..kPluginHostSocketFd), so that
// moving one into place never overwrites another.
constexpr int kHighFd = 10;

int high_cloexec(int fd) {
  const int high = ::fcntl(fd, F_DUPFD_CLOEXEC, kHighFd);
  ::close(fd);
  return high;
}

// The child between fork and exec: only async-signal-safe calls.
[[noreturn]] void become_host(char* const* argv, int socket, int null_input, pid_t parent, long open_max) {
  // Die with the parent: a plugin blocked in a call would otherwise outlive
  // a program killed before it could kill its host.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);  // the parent died before prctl
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  ::signal(SIGPIPE, SIG_DFL);
  // dup2 clears close-on-exec on the copy: these three and stderr survive.
  if (::dup2(socket, kPluginHostSocketFd) < 0 || ::dup2(null_input, 0) < 0 || ::dup2(2, 1) < 0) ::_exit(127);
  // Everything else goes, whether or not it was opened close-on-exec.
  if (::syscall(SYS_close_range, kPluginHostSocketFd + 1, ~0u, 0) != 0) {
    for (long fd = kPluginHostSocketFd + 1; fd < open_max; ++fd) ::close(static_cast<int>(fd));
  }
  ::execv(argv[0], argv);
  ::_exit(127);
}

}  // namespace

HostProcess::HostProcess(const std::vector<std::string>& argv) {
  if (argv.empty()) throw std::runtime_error("no plugin host to start");
  std::vector<char*> args;
  for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  int sockets[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0)
    throw std::runtime_error(std::string("cannot make the plugin host's socket: ") + std::strerror(errno));
  const int parent_end = high_cloexec(sockets[0]);
  const int child_end = high_cloexec(sockets[1]);
  const int null_input = high_cloexec(::open("/dev/null", O_RDONLY | O_CLOEXEC));
  if (parent_end < 0 || child_end < 0 || null_input < 0) {
    for (int fd : {parent_end, child_end, null_input})
      if (fd >= 0) ::close(fd);
    throw std::runtime_error(std::string("cannot set up the plugin host's descriptors: ") + std::strerror(errno));
  }
  const pid_t parent = ::getpid();
  const long open_max = ::sysconf(_SC_OPEN_MAX);  // before the fork: sysconf is not async-signal-safe
  const pid_t pid = ::fork();
  if (pid == 0) become_host(args.data(), child_end, null_input, parent, open_max > 0 ? open_max : 1024);
  const int fork_error = errno;
  ::close(child_end);
  ::close(null_input);
  if (pid < 0) {
    ::close(parent_end);
    throw std::runtime_error(std::string("cannot start the plugin host: ") + std::strerror(fork_error));
  }
  pid_ = pid;
  socket_ = parent_end;
}

void HostProcess::signal(int number) const {
  if (pid_ > 0) ::kill(pid_, number);
}

std::string HostProcess::end(double grace_s) {
  if (pid_ <= 0) return ended_;
  if (socket_ >= 0) ::close(socket_);
  socket_ = -1;
  int status = 0;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(grace_s));
  pid_t done = 0;
  while ((done = ::waitpid(pid_, &status, WNOHANG)) == 0 && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  if (done == 0) {
    ::kill(pid_, SIGKILL);
    while ((done = ::waitpid(pid_, &status, 0)) < 0 && errno == EINTR) {
    }
  }
  ended_ = done == pid_ ? exit_text(status) : "lost (waitpid failed)";
  pid_ = -1;
  return ended_;
}

std::string HostProcess::kill_now() {
  if (pid_ > 0) ::kill(pid_, SIGKILL);
  return end(1.0);
}

}  // namespace wiper::controllers

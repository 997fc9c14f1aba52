#include "controllers/plugin_host.h"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "controllers/plugin_host_protocol.h"
#include "core/parameter_error.h"

namespace wiper::controllers {

void PluginHostOptions::validate() const {
  require_in_range("plugin_host.call_timeout_s", call_timeout_s, 0, 3600, Bound::kOpen, Bound::kClosed, "s");
  require_in_range("plugin_host.load_timeout_s", load_timeout_s, 0, 3600, Bound::kOpen, Bound::kClosed, "s");
}

namespace {

using Clock = std::chrono::steady_clock;

enum class Received { kWhole, kClosed, kTimedOut };

// One whole record, or the end of the stream, or the deadline.
Received receive_before(int socket, void* data, std::size_t size, Clock::time_point deadline) {
  char* bytes = static_cast<char*>(data);
  while (size > 0) {
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return Received::kTimedOut;
    pollfd wait_for{socket, POLLIN, 0};
    const int ready = ::poll(&wait_for, 1, static_cast<int>(std::min<long long>(left, 60000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) return Received::kClosed;
    if (ready == 0) continue;  // the deadline is checked at the top
    const ssize_t got = ::recv(socket, bytes, size, MSG_DONTWAIT);
    if (got < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)) continue;
    if (got <= 0) return Received::kClosed;
    bytes += got;
    size -= static_cast<std::size_t>(got);
  }
  return Received::kWhole;
}

Clock::time_point after(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

std::string exit_text(int status) {
  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    return "killed by signal " + std::to_string(signal) + " (" + ::strsignal(signal) + ")";
  }
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended (wait status " + std::to_string(status) + ")";
}

// The child process and its socket; ended (killed if need be) and reaped once.
class HostProcess {
 public:
  HostProcess(pid_t pid, int socket) : pid_(pid), socket_(socket) {}
  HostProcess(const HostProcess&) = delete;
  HostProcess& operator=(const HostProcess&) = delete;
  ~HostProcess() { end(1.0); }

  int socket() const { return socket_; }
  bool running() const { return pid_ > 0; }

  // Waits up to `grace_s` for the child to leave by itself, then kills it.
  // Returns how it ended.
  std::string end(double grace_s) {
    if (pid_ <= 0) return ended_;
    if (socket_ >= 0) ::close(socket_);
    socket_ = -1;
    int status = 0;
    const auto deadline = after(grace_s);
    pid_t done = 0;
    while ((done = ::waitpid(pid_, &status, WNOHANG)) == 0 && Clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    if (done == 0) {
      ::kill(pid_, SIGKILL);
      while ((done = ::waitpid(pid_, &status, 0)) < 0 && errno == EINTR) {
      }
    }
    ended_ = done == pid_ ? exit_text(status) : "lost (waitpid failed)";
    pid_ = -1;
    return ended_;
  }
  std::string kill_now() {
    if (pid_ > 0) ::kill(pid_, SIGKILL);
    return end(1.0);
  }

 private:
  pid_t pid_;
  int socket_;
  std::string ended_;
};

class IsolatedPluginController final : public Controller {
 public:
  IsolatedPluginController(std::string library, std::unique_ptr<HostProcess> process, PluginHostOptions options)
      : library_(std::move(library)), process_(std::move(process)), options_(options) {}
  ~IsolatedPluginController() override {
    if (process_->running()) {
      const host::Request quit;  // kQuit: the child destroys the instance and exits
      host::send_all(process_->socket(), &quit, sizeof quit);
    }
  }
  IsolatedPluginController(const IsolatedPluginController&) = delete;
  IsolatedPluginController& operator=(const IsolatedPluginController&) = delete;

  void reset(const PlantConstants& constants, double t0_s) override {
    host::Request request;
    request.call = host::Call::kReset;
    request.constants = constants;
    request.t0_s = t0_s;
    exchange(request);
  }
  void on_impact(const ImpactEvent& event) override {
    host::Request request;
    request.call = host::Call::kImpact;
    request.event = event;
    exchange(request);
  }
  ArmCommand on_tick(const ArmMeasurement& arms) override {
    host::Request request;
    request.call = host::Call::kTick;
    request.arms = arms;
    return exchange(request).command;
  }

 private:
  std::string library_;
  std::unique_ptr<HostProcess> process_;
  PluginHostOptions options_;
  std::string fault_;  // set once the child is gone: every later call repeats it

  [[noreturn]] void fail(const std::string& problem) {
    fault_ = "plugin " + library_ + " " + problem;
    throw std::runtime_error(fault_);
  }

  host::Reply exchange(const host::Request& request) {
    if (!fault_.empty()) throw std::runtime_error(fault_);
    const char* call = host::to_string(request.call);
    if (!host::send_all(process_->socket(), &request, sizeof request))
      fail(std::string("died before ") + call + ": its process " + process_->end(1.0));
    host::Reply reply;
    switch (receive_before(process_->socket(), &reply, sizeof reply, after(options_.call_timeout_s))) {
      case Received::kWhole: break;
      case Received::kClosed: fail(std::string("died in ") + call + ": its process " + process_->end(1.0));
      case Received::kTimedOut:
        process_->kill_now();
        fail(std::string("did not answer ") + call + " within " + format_number(options_.call_timeout_s) +
             " s: its process was killed");
    }
    if (reply.status != host::Status::kOk)
      throw std::runtime_error("plugin " + library_ + " failed in " + call + ": " + reply.message);
    return reply;
  }
};

[[noreturn]] void refuse(const std::string& path, const std::string& reason) {
  throw ParameterError("controller.plugin", path, "a controller plugin that loads in the plugin host", reason);
}

// The refusal as the loader raised it in the child, with the same message.
[[noreturn]] void rethrow(const host::LoadReply& loaded, const std::string& path) {
  const std::string name = loaded.name, value = loaded.value, allowed = loaded.allowed, message = loaded.message;
  if (name.empty()) refuse(path, message);
  const std::string plain = ParameterError(name, value, allowed).what();
  std::string reason;
  if (message.size() > plain.size() + 3 && message.compare(0, plain.size() + 2, plain + " (") == 0)
    reason = message.substr(plain.size() + 2, message.size() - plain.size() - 3);
  throw ParameterError(name, value, allowed, reason);
}

}  // namespace

std::unique_ptr<Controller> load_isolated_plugin_controller(
    const std::string& library_path, const std::map<std::string, std::string>& parameters,
    const PluginHostOptions& options) {
  options.validate();
  int sockets[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0)
    refuse(library_path, std::string("cannot make the plugin host's socket: ") + std::strerror(errno));
  // Output buffered now would be written twice, once by each process.
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(sockets[0]);
    ::close(sockets[1]);
    refuse(library_path, std::string("cannot start the plugin host: ") + std::strerror(errno));
  }
  if (pid == 0) {
    // Die with the parent: a plugin blocked in a call would otherwise outlive
    // a program killed before it could kill the child (the socket's end wakes
    // only a child that is waiting for a request).
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(0);  // the parent died before prctl
    ::close(sockets[0]);
    host::serve(sockets[1], library_path, parameters);
  }
  ::close(sockets[1]);
  auto process = std::make_unique<HostProcess>(pid, sockets[0]);
  host::LoadReply loaded;
  switch (receive_before(process->socket(), &loaded, sizeof loaded, after(options.load_timeout_s))) {
    case Received::kWhole: break;
    case Received::kClosed: refuse(library_path, "its plugin host died while loading it: " + process->end(1.0));
    case Received::kTimedOut:
      process->kill_now();
      refuse(library_path, "it did not finish loading within " + format_number(options.load_timeout_s) + " s");
  }
  if (loaded.status != host::Status::kOk) {
    process->end(1.0);
    rethrow(loaded, library_path);
  }
  return std::make_unique<IsolatedPluginController>(library_path, std::move(process), options);
}

}  // namespace wiper::controllers

#pragma once
// One plugin host process (plugin_host.h): started by fork and exec with the
// child's end of a socket pair as its descriptor kPluginHostSocketFd and no
// other descriptor but stdin (/dev/null), stdout and stderr (both the
// program's stderr); ended, killed if need be, and reaped once.

#include <sys/types.h>

#include <string>
#include <vector>

namespace wiper::controllers {

class HostProcess {
 public:
  // Starts argv (argv[0] a path). Throws std::runtime_error with the reason
  // when it cannot (no socket, no fork); an exec that fails is a child that
  // exits with status 127 at once.
  explicit HostProcess(const std::vector<std::string>& argv);
  HostProcess(const HostProcess&) = delete;
  HostProcess& operator=(const HostProcess&) = delete;
  ~HostProcess() { end(1.0); }

  int socket() const { return socket_; }
  bool running() const { return pid_ > 0; }
  void signal(int number) const;

  // Closes the socket, waits up to `grace_s` for the host to leave by itself,
  // then kills it. Returns how it ended ("exited with status 0", "killed by
  // signal 11 (Segmentation fault)").
  std::string end(double grace_s);
  std::string kill_now();

 private:
  pid_t pid_ = -1;
  int socket_ = -1;
  std::string ended_;
};

}  // namespace wiper::controllers

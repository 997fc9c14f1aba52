#pragma once
// Headless Chromium driven over the DevTools protocol on a pipe
// (--remote-debugging-pipe: commands on the browser's fd 3, replies and
// events on its fd 4, each message JSON ended by a NUL byte), so the report's
// browser test needs no network port, no WebSocket and no library.

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wiper::test {

// The chromium program: $WIPER_CHROMIUM, else `chromium` or
// `chromium-browser` on PATH; empty when there is none.
std::string find_chromium();

class DevtoolsPipe {
 public:
  // Starts the browser headless, offline-minded flags, a fresh profile in
  // `profile_dir`; its own messages go to `log_file`.
  DevtoolsPipe(const std::string& chromium, const std::string& profile_dir, const std::string& log_file);
  ~DevtoolsPipe();
  DevtoolsPipe(const DevtoolsPipe&) = delete;
  DevtoolsPipe& operator=(const DevtoolsPipe&) = delete;

  // Sends a command (to a page's session when `session` is given) and waits
  // for its reply; throws std::runtime_error on an error reply or a timeout.
  nlohmann::json call(const std::string& method, const nlohmann::json& params = nlohmann::json::object(),
                      const std::string& session = {}, std::chrono::seconds timeout = std::chrono::seconds(30));
  // Waits until an event `method` of `session` has arrived (also one before
  // the call); false on timeout.
  bool wait_for_event(const std::string& method, const std::string& session, std::chrono::seconds timeout);
  // Every event received so far, in order.
  const std::vector<nlohmann::json>& events() const { return events_; }
  void clear_events() { events_.clear(); }

 private:
  pid_t pid_ = -1;
  int to_browser_ = -1, from_browser_ = -1;
  int next_id_ = 1;
  std::string buffer_;
  std::vector<nlohmann::json> events_;
  std::vector<nlohmann::json> replies_;
  // Reads what has arrived within `timeout`; false when nothing came.
  bool receive(std::chrono::milliseconds timeout);
};

}  // namespace wiper::test

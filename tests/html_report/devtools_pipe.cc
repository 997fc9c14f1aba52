#include "devtools_pipe.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace wiper::test {

namespace {

bool executable(const std::filesystem::path& path) { return ::access(path.c_str(), X_OK) == 0; }

}  // namespace

std::string find_chromium() {
  if (const char* given = std::getenv("WIPER_CHROMIUM"); given && *given) return executable(given) ? given : "";
  const char* path = std::getenv("PATH");
  std::string directories = path ? path : "/usr/bin:/bin";
  for (const char* name : {"chromium", "chromium-browser"}) {
    size_t start = 0;
    while (start <= directories.size()) {
      const size_t colon = directories.find(':', start);
      const std::string dir = directories.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
      const std::filesystem::path candidate = std::filesystem::path(dir.empty() ? "." : dir) / name;
      if (executable(candidate)) return candidate.string();
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
  }
  return {};
}

DevtoolsPipe::DevtoolsPipe(const std::string& chromium, const std::string& profile_dir, const std::string& log_file) {
  ::signal(SIGPIPE, SIG_IGN);  // a browser that died is an error reply, not a killed test
  int commands[2], replies[2];
  if (::pipe(commands) != 0 || ::pipe(replies) != 0) throw std::runtime_error("pipe failed");
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    // The browser reads fd 3 and writes fd 4: move our ends there, out of the
    // way of each other first.
    const int in = ::fcntl(commands[0], F_DUPFD, 10), out = ::fcntl(replies[1], F_DUPFD, 10);
    ::dup2(in, 3);
    ::dup2(out, 4);
    const int log = ::open(log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (log >= 0) {
      ::dup2(log, 1);
      ::dup2(log, 2);
    }
    for (int fd = 5; fd < 1024; ++fd) ::close(fd);
    const std::string profile = "--user-data-dir=" + profile_dir;
    const char* argv[] = {chromium.c_str(), "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                          "--no-first-run", "--disable-background-networking", "--disable-component-update",
                          "--disable-sync", "--disable-extensions", "--mute-audio", "--remote-debugging-pipe",
                          profile.c_str(), "about:blank", nullptr};
    ::execv(chromium.c_str(), const_cast<char* const*>(argv));
    ::_exit(127);
  }
  ::close(commands[0]);
  ::close(replies[1]);
  to_browser_ = commands[1];
  from_browser_ = replies[0];
}

DevtoolsPipe::~DevtoolsPipe() {
  try {
    call("Browser.close", nlohmann::json::object(), {}, std::chrono::seconds(5));
  } catch (const std::exception&) {
  }
  ::close(to_browser_);
  ::close(from_browser_);
  for (int i = 0; i < 50; ++i) {
    if (::waitpid(pid_, nullptr, WNOHANG) == pid_) return;
    ::usleep(100000);
  }
  ::kill(pid_, SIGKILL);
  ::waitpid(pid_, nullptr, 0);
}

bool DevtoolsPipe::receive(std::chrono::milliseconds timeout) {
  pollfd fd{from_browser_, POLLIN, 0};
  if (::poll(&fd, 1, static_cast<int>(timeout.count())) <= 0) return false;
  char chunk[65536];
  const ssize_t count = ::read(from_browser_, chunk, sizeof chunk);
  if (count <= 0) throw std::runtime_error("the browser closed its DevTools pipe (see its log)");
  buffer_.append(chunk, static_cast<size_t>(count));
  for (size_t end = buffer_.find('\0'); end != std::string::npos; end = buffer_.find('\0')) {
    nlohmann::json message = nlohmann::json::parse(buffer_.substr(0, end));
    buffer_.erase(0, end + 1);
    (message.contains("id") ? replies_ : events_).push_back(std::move(message));
  }
  return true;
}

nlohmann::json DevtoolsPipe::call(const std::string& method, const nlohmann::json& params, const std::string& session,
                                  std::chrono::seconds timeout) {
  const int id = next_id_++;
  nlohmann::json message = {{"id", id}, {"method", method}, {"params", params}};
  if (!session.empty()) message["sessionId"] = session;
  const std::string text = message.dump() + std::string(1, '\0');
  for (size_t sent = 0; sent < text.size();) {
    const ssize_t n = ::write(to_browser_, text.data() + sent, text.size() - sent);
    if (n <= 0) throw std::runtime_error("cannot write to the browser's DevTools pipe");
    sent += static_cast<size_t>(n);
  }
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    for (auto it = replies_.begin(); it != replies_.end(); ++it)
      if ((*it)["id"] == id) {
        nlohmann::json reply = *it;
        replies_.erase(it);
        if (reply.contains("error")) throw std::runtime_error(method + ": " + reply["error"].dump());
        return reply.value("result", nlohmann::json::object());
      }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) throw std::runtime_error(method + ": no reply within " + std::to_string(timeout.count()) + " s");
    receive(left);
  }
}

bool DevtoolsPipe::wait_for_event(const std::string& method, const std::string& session, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    for (const nlohmann::json& e : events_)
      if (e.value("method", "") == method && e.value("sessionId", "") == session) return true;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    receive(left);
  }
}

}  // namespace wiper::test

#include "render/ffmpeg_encoder.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <pthread.h>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "core/parameter_error.h"
#include "render/render_error.h"

extern char** environ;

namespace wiper::render {

namespace {

// Blocks SIGPIPE on this thread while writing to ffmpeg, so that an ffmpeg
// that died makes write() fail with EPIPE instead of killing the program;
// a SIGPIPE raised meanwhile is consumed before the mask is restored.
class SigpipeBlocked {
 public:
  SigpipeBlocked() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
  }
  ~SigpipeBlocked() {
    sigset_t pending;
    sigpending(&pending);
    if (!was_pending_ && sigismember(&pending, SIGPIPE) == 1) {
      const timespec zero{0, 0};
      sigtimedwait(&pipe_, nullptr, &zero);
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }

 private:
  sigset_t pipe_{}, old_{};
  bool was_pending_ = false;
};

std::string tail_of(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::ostringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  if (s.size() > 600) s = "..." + s.substr(s.size() - 600);
  return s.empty() ? std::string("no message") : s;
}

}  // namespace

FfmpegEncoder::FfmpegEncoder(const EncoderOptions& options) : options_(options) {
  if (options.width < 2 || options.height < 2 || options.width % 2 || options.height % 2)
    throw ParameterError("video size", std::to_string(options.width) + "x" + std::to_string(options.height),
                         "even width and height (H.264 4:2:0)");
  const std::filesystem::path parent = options.output.parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent))
    throw RenderError("cannot write " + options.output.string() + ": " + parent.string() + " is not a directory");
  partial_ = options.output.string() + ".partial";
  log_ = options.output.string() + ".ffmpeg-log";
  const std::string size = std::to_string(options.width) + "x" + std::to_string(options.height);
  const std::string rate = format_number(options.fps);
  std::vector<std::string> args = {options.program, "-hide_banner", "-loglevel", "error", "-y",
                                   "-f", "rawvideo", "-pix_fmt", "rgb24", "-video_size", size,
                                   "-framerate", rate, "-i", "pipe:0", "-an",
                                   "-c:v", "libx264", "-preset", "veryfast", "-crf", "18",
                                   "-pix_fmt", "yuv420p", "-movflags", "+faststart",
                                   // Deterministic output: no encoder tag with a version, no creation time.
                                   "-fflags", "+bitexact", "-flags:v", "+bitexact", "-map_metadata", "-1",
                                   "-f", "mp4", partial_.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw RenderError(std::string("cannot make a pipe to ffmpeg: ") + std::strerror(errno));
  // A larger pipe lets rendering run ahead of the encoder by a frame or so.
  fcntl(fds[1], F_SETPIPE_SZ, 1 << 20);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int spawned = posix_spawnp(&child_, options.program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  if (spawned != 0) {
    close(fds[1]);
    child_ = -1;
    std::error_code ignored;
    std::filesystem::remove(log_, ignored);
    if (spawned == ENOENT)
      throw RenderError("the program '" + options.program +
                        "' was not found: install Debian's ffmpeg package (or write PNG frames with --frames)");
    throw RenderError("cannot start '" + options.program + "': " + std::strerror(spawned));
  }
  pipe_ = fds[1];
}

FfmpegEncoder::~FfmpegEncoder() {
  if (pipe_ >= 0) close(pipe_);
  if (child_ > 0) {
    kill(child_, SIGTERM);
    wait_for_child();
  }
  std::error_code ignored;
  std::filesystem::remove(partial_, ignored);
  std::filesystem::remove(log_, ignored);
}

int FfmpegEncoder::wait_for_child() {
  int status = 0;
  while (waitpid(child_, &status, 0) < 0 && errno == EINTR) {
  }
  child_ = -1;
  return status;
}

void FfmpegEncoder::fail(const std::string& what) {
  if (pipe_ >= 0) close(pipe_);
  pipe_ = -1;
  int status = 0;
  if (child_ > 0) status = wait_for_child();
  std::string message = "ffmpeg " + what;
  if (WIFEXITED(status)) message.append(" (exit status ").append(std::to_string(WEXITSTATUS(status))).append(")");
  if (WIFSIGNALED(status)) message.append(" (killed by signal ").append(std::to_string(WTERMSIG(status))).append(")");
  message.append(" writing ").append(options_.output.string()).append(": ").append(tail_of(log_));
  throw RenderError(message);
}

void FfmpegEncoder::write(const Image& frame) {
  if (frame.width != options_.width || frame.height != options_.height)
    throw RenderError("a frame of " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                      " for a video of " + std::to_string(options_.width) + "x" + std::to_string(options_.height));
  if (pipe_ < 0) throw RenderError("the encoder of " + options_.output.string() + " is closed");
  SigpipeBlocked blocked;
  const std::uint8_t* data = frame.pixels.data();
  size_t left = frame.pixels.size();
  while (left > 0) {
    const ssize_t n = ::write(pipe_, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("stopped reading frames");
    }
    data += n;
    left -= static_cast<size_t>(n);
  }
  ++frames_;
}

void FfmpegEncoder::finish() {
  if (pipe_ < 0) throw RenderError("the encoder of " + options_.output.string() + " is closed");
  close(pipe_);
  pipe_ = -1;
  const int status = wait_for_child();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string message = "ffmpeg failed";
    if (WIFEXITED(status)) message.append(" (exit status ").append(std::to_string(WEXITSTATUS(status))).append(")");
    message.append(" writing ").append(options_.output.string()).append(": ").append(tail_of(log_));
    throw RenderError(message);
  }
  std::error_code error;
  std::filesystem::rename(partial_, options_.output, error);
  if (error) throw RenderError("cannot move the video to " + options_.output.string() + ": " + error.message());
  std::filesystem::remove(log_, error);
}

}  // namespace wiper::render

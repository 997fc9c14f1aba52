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
#include "render/yuv420.h"

extern char** environ;

namespace wiper::render {

namespace {

// Writes all of `data` to `fd`; false when the reader has gone.
bool write_all(int fd, const std::uint8_t* data, size_t left) {
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    left -= static_cast<size_t>(n);
  }
  return true;
}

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
                                   "-f", "rawvideo", "-pix_fmt", "yuv420p", "-video_size", size,
                                   "-framerate", rate, "-i", "pipe:0", "-an",
                                   "-c:v", "libx264", "-preset", "veryfast", "-crf", "18",
                                   "-pix_fmt", "yuv420p", "-colorspace", "bt709", "-color_primaries", "bt709",
                                   "-color_trc", "bt709", "-color_range", "tv", "-movflags", "+faststart",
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
  writer_ = std::thread([this] { write_queued(); });
}

void FfmpegEncoder::write_queued() {
  // An ffmpeg that died makes write() fail with EPIPE instead of killing the
  // program: SIGPIPE stays blocked on this thread, which ends after it.
  sigset_t pipe_signal;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, nullptr);
  std::vector<std::uint8_t> planes;
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !queued_.empty() || closing_; });
    if (queued_.empty()) return;
    Image frame = std::move(queued_.front());
    queued_.pop_front();
    writing_ = true;
    lock.unlock();
    rgb_to_yuv420(frame, planes);
    lock.lock();
    spare_.push_back(std::move(frame));  // free to draw into again
    changed_.notify_all();
    lock.unlock();
    const bool written = write_all(pipe_, planes.data(), planes.size());
    lock.lock();
    writing_ = false;
    changed_.notify_all();
    if (!written) {
      broken_ = true;
      queued_.clear();
      return;
    }
  }
}

void FfmpegEncoder::stop_writer() {
  if (!writer_.joinable()) return;
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  writer_.join();
}

FfmpegEncoder::~FfmpegEncoder() {
  if (writer_.joinable()) {
    // Unfinished: drop what waits, and stop ffmpeg so that a write in
    // progress returns.
    {
      std::lock_guard lock(mutex_);
      queued_.clear();
    }
    if (child_ > 0) kill(child_, SIGTERM);
    stop_writer();
  }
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
  stop_writer();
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

void FfmpegEncoder::submit(Image& frame) {
  if (frame.width != options_.width || frame.height != options_.height)
    throw RenderError("a frame of " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                      " for a video of " + std::to_string(options_.width) + "x" + std::to_string(options_.height));
  if (pipe_ < 0) throw RenderError("the encoder of " + options_.output.string() + " is closed");
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queued_.size() < kQueuedFrames || broken_; });
  if (broken_) {
    lock.unlock();
    fail("stopped reading frames");
  }
  queued_.push_back(std::move(frame));
  frame = Image();
  if (!spare_.empty()) {
    frame = std::move(spare_.back());
    spare_.pop_back();
  }
  lock.unlock();
  changed_.notify_all();
  ++frames_;
}

void FfmpegEncoder::drain() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return (queued_.empty() && !writing_) || broken_; });
  if (broken_) {
    lock.unlock();
    fail("stopped reading frames");
  }
}

void FfmpegEncoder::finish() {
  if (pipe_ < 0) throw RenderError("the encoder of " + options_.output.string() + " is closed");
  stop_writer();
  if (broken_) fail("stopped reading frames");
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

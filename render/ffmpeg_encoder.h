#pragma once
// Encodes frames to an H.264 MP4 through the `ffmpeg` program: raw 4:2:0
// frames (yuv420.h; BT.709, and the video says so) go down a pipe to its
// standard input (linking libavcodec would make the binary GPL-bound; the
// pipe keeps the project free of that). The video
// appears under its final name only when ffmpeg has finished successfully.
// A writer thread of the encoder's own converts each frame and feeds the
// pipe; the caller may draw the next frame meanwhile (submit()) or wait for
// it (drain()).

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <mutex>
#include <string>
#include <sys/types.h>
#include <thread>
#include <vector>

#include "render/image.h"

namespace wiper::render {

struct EncoderOptions {
  std::filesystem::path output;   // the .mp4 to write
  int width = 1280, height = 720;  // even: H.264's 4:2:0 chroma needs it
  double fps = 30;
  std::string program = "ffmpeg";  // looked up on PATH unless it holds a '/'
};

class FfmpegEncoder {
 public:
  // Starts ffmpeg. Throws RenderError when the program is missing or cannot start.
  explicit FfmpegEncoder(const EncoderOptions& options);
  // Stops an unfinished encoder and removes its partial output.
  ~FfmpegEncoder();
  FfmpegEncoder(const FfmpegEncoder&) = delete;
  FfmpegEncoder& operator=(const FfmpegEncoder&) = delete;

  // Queues `frame` for the writer thread and gives back in `frame` a buffer
  // already written, to draw the next frame into: frames are swapped, never
  // copied. Waits while kQueuedFrames frames wait already. Throws RenderError
  // when the image has the wrong size or ffmpeg stopped reading (with the end
  // of its error output).
  void submit(Image& frame);
  // Waits until every submitted frame is in ffmpeg's pipe. Throws like submit().
  void drain();
  // Closes the stream, waits for ffmpeg and moves the video into place.
  // Throws RenderError when ffmpeg fails.
  void finish();
  int frames_written() const { return frames_; }

  // Frames drawn ahead of the one ffmpeg is taking: two, a double buffer.
  static constexpr size_t kQueuedFrames = 2;

 private:
  EncoderOptions options_;
  std::filesystem::path partial_, log_;
  pid_t child_ = -1;
  int pipe_ = -1;
  int frames_ = 0;

  // The writer thread and what it shares with the caller, under mutex_.
  std::thread writer_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Image> queued_;
  std::vector<Image> spare_;
  bool closing_ = false;
  bool writing_ = false;
  bool broken_ = false;  // ffmpeg stopped reading

  void write_queued();
  void stop_writer();
  [[noreturn]] void fail(const std::string& what);
  int wait_for_child();
};

}  // namespace wiper::render

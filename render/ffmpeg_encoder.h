#pragma once
// Encodes frames to an H.264 MP4 through the `ffmpeg` program: raw rgb24
// frames go down a pipe to its standard input (linking libavcodec would make
// the binary GPL-bound; the pipe keeps the project free of that). The video
// appears under its final name only when ffmpeg has finished successfully.

#include <filesystem>
#include <string>
#include <sys/types.h>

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

  // Throws RenderError when the image has the wrong size or ffmpeg stopped
  // reading (with the end of its error output).
  void write(const Image& frame);
  // Closes the stream, waits for ffmpeg and moves the video into place.
  // Throws RenderError when ffmpeg fails.
  void finish();
  int frames_written() const { return frames_; }

 private:
  EncoderOptions options_;
  std::filesystem::path partial_, log_;
  pid_t child_ = -1;
  int pipe_ = -1;
  int frames_ = 0;

  [[noreturn]] void fail(const std::string& what);
  int wait_for_child();
};

}  // namespace wiper::render

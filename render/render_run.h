#pragma once
// Renders a run directory (docs/recording.md) to an H.264 MP4 and/or PNG
// frames: the public entry point of wiper_render, used by `wiper render` and
// `wiper run --video`. It reads the recording and never steps a plant, so a
// run can be drawn again at any size or camera without simulating again.
//
// Output frames are at times t0 + i / fps for as long as the recording's
// frames last, i = 0 .. floor((frames - 1) fps / frame_rate_hz); each shows
// the recorded frame at or just before its time (never interpolated). At the
// recording's own rate (the default) every recorded frame is one video frame.

#include <filesystem>
#include <string>
#include <vector>

#include "render/gl_renderer.h"
#include "render/recording.h"

namespace wiper::render {

struct RenderOptions {
  std::filesystem::path video;       // the .mp4 to write; empty: none
  std::filesystem::path frames_dir;  // PNG frames frame_000000.png, ...; empty: none
  int width = 1280;                  // even, in [16, 7680]
  int height = 720;                  // even, in [16, 4320]
  double fps = 0;                    // 0: the recording's frame_rate_hz; else in (0, 240]
  std::string camera = "table";      // camera.h: "table" or "tilt"
  Antialiasing antialiasing = Antialiasing::kEdgeFilter;  // gl_renderer.h
  std::filesystem::path models_dir;  // empty: mesh.h's default_models_directory()
  std::string ffmpeg = "ffmpeg";     // the encoder program
  bool progress = false;             // a progress bar on stderr
};

// Refuses (ParameterError) odd or out-of-range sizes, a bad fps, an unknown
// camera, and options that ask for no output at all.
void validate(const RenderOptions& options);

struct RenderSummary {
  int frames = 0;           // frames rendered (and encoded)
  double fps = 0;           // the output frame rate
  double duration_s = 0;    // of the video: frames / fps
  double elapsed_s = 0;     // wall-clock time spent
};

// The recorded frame each output frame shows, in order. Throws ParameterError
// when that would be more than 10^7 frames.
std::vector<int> output_frames(const Recording& recording, double fps);

// Throws RecordingError (a malformed recording), ParameterError (options) or
// RenderError (OSMesa, ffmpeg, files).
RenderSummary render_run_directory(const std::filesystem::path& run_directory, const RenderOptions& options);

}  // namespace wiper::render

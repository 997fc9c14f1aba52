#include "render/render_run.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/parameter_error.h"
#include "render/camera.h"
#include "render/ffmpeg_encoder.h"
#include "render/frame_renderer.h"
#include "render/png_writer.h"
#include "render/read_recording.h"
#include "report/atomic_file.h"
#include "report/progress_bar.h"

namespace wiper::render {

void validate(const RenderOptions& o) {
  const std::string size = std::to_string(o.width) + "x" + std::to_string(o.height);
  if (o.width < 16 || o.width > 7680 || o.height < 16 || o.height > 4320)
    throw ParameterError("--size", size, "16x16 .. 7680x4320");
  if (o.width % 2 || o.height % 2) throw ParameterError("--size", size, "even width and height", "H.264 4:2:0");
  if (!(o.fps == 0 || (o.fps > 0 && o.fps <= 240)))
    throw ParameterError("--fps", format_number(o.fps), "(0, 240] frames/s");
  std::string cameras;
  bool known = false;
  for (const std::string& name : camera_names()) {
    known = known || name == o.camera;
    cameras.append(cameras.empty() ? "" : ", ").append(name);
  }
  if (!known) throw ParameterError("--camera", o.camera, cameras);
  if (o.video.empty() && o.frames_dir.empty())
    throw ParameterError("outputs", "none", "a video (--out FILE.mp4) and/or PNG frames (--frames DIR)");
}

std::vector<int> output_frames(const Recording& recording, double fps) {
  const double rate = recording.meta.frame_rate_hz;
  const int recorded = static_cast<int>(recording.frames.size());
  // The small allowance keeps a frame whose time is a whole multiple from
  // being lost to rounding.
  const double wanted = std::floor((recorded - 1) * fps / rate + 1e-9) + 1;
  constexpr double kMaxFrames = 1e7;  // 3.8 days at 30 frames/s
  if (wanted > kMaxFrames)
    throw ParameterError("--fps", format_number(fps), "a rate giving at most 10^7 frames",
                         "the recording would become " + format_number(wanted) + " frames");
  const auto count = static_cast<int>(wanted);
  std::vector<int> frames;
  frames.reserve(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i)
    frames.push_back(std::min(recorded - 1, static_cast<int>(std::floor(i * rate / fps + 1e-9))));
  return frames;
}

namespace {

// The progress line's detail: "900/1801 frames, 61.0 frames/s".
std::string frames_done(size_t done, size_t total, std::chrono::steady_clock::time_point start) {
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  char text[96];
  std::snprintf(text, sizeof text, "%zu/%zu frames, %.1f frames/s", done, total,
                seconds > 0 ? static_cast<double>(done) / seconds : 0.0);
  return text;
}

}  // namespace

RenderSummary render_run_directory(const std::filesystem::path& run_directory, const RenderOptions& options) {
  validate(options);
  const auto start = std::chrono::steady_clock::now();
  const Recording recording = read_recording(run_directory);
  const double fps = options.fps > 0 ? options.fps : recording.meta.frame_rate_hz;
  const std::vector<int> frames = output_frames(recording, fps);

  FrameRenderer renderer(recording, {options.width, options.height, options.camera, options.antialiasing, options.models_dir});
  if (!options.frames_dir.empty()) report::ensure_directory(options.frames_dir);
  std::optional<FfmpegEncoder> encoder;
  if (!options.video.empty()) {
    if (options.video.has_parent_path()) report::ensure_directory(options.video.parent_path());
    encoder.emplace(EncoderOptions{options.video, options.width, options.height, fps, options.ffmpeg});
  }
  report::ProgressBar progress("render", options.progress);
  const auto rendering_start = std::chrono::steady_clock::now();
  Image image;
  for (size_t i = 0; i < frames.size(); ++i) {
    renderer.render(frames[i], image);
    if (!options.frames_dir.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06zu.png", i);
      write_png(options.frames_dir / name, image);
    }
    // The encoder's thread converts and writes the frame; the next one is
    // drawn once it is in ffmpeg's pipe. Drawing it meanwhile (frames queued)
    // measured slower on two shared cores, and cost more CPU a frame
    // (docs/performance.md): the cores, not the waits, are the limit, and
    // ffmpeg encodes in its own threads meanwhile anyway.
    if (encoder) {
      encoder->submit(image);
      encoder->drain();
    }
    if (options.progress)
      progress.update(static_cast<double>(i + 1) / static_cast<double>(frames.size()),
                      frames_done(i + 1, frames.size(), rendering_start));
  }
  if (encoder) encoder->finish();
  progress.finish();
  RenderSummary summary;
  summary.frames = static_cast<int>(frames.size());
  summary.fps = fps;
  summary.duration_s = summary.frames / fps;
  summary.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace wiper::render

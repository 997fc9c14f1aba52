#include "cli/render_command.h"

#include <charconv>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/exit_codes.h"
#include "core/parameter_error.h"
#include "render/camera.h"
#include "render/render_run.h"
#include "report/progress_bar.h"

namespace wiper::cli {

namespace {

struct RenderRequest {
  std::filesystem::path run_dir;
  render::RenderOptions options;
  std::string size = "1280x720";
  std::string antialias = "edge";
  bool quiet = false;
};

// "1280x720" -> width, height.
void parse_size(const std::string& text, render::RenderOptions& options) {
  const size_t x = text.find('x');
  const auto parse = [&](std::string_view part, int& value) {
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    return error == std::errc() && end == part.data() + part.size() && !part.empty();
  };
  const std::string_view all(text);
  if (x == std::string::npos || !parse(all.substr(0, x), options.width) || !parse(all.substr(x + 1), options.height))
    throw ParameterError("--size", text, "WIDTHxHEIGHT in pixels, e.g. 1280x720");
}

int run_render(RenderRequest& request) {
  parse_size(request.size, request.options);
  request.options.antialiasing = render::antialiasing_from_string(request.antialias);
  request.options.progress = !request.quiet && report::ProgressBar::stderr_is_terminal();
  const render::RenderSummary summary = render::render_run_directory(request.run_dir, request.options);
  char line[160];
  std::snprintf(line, sizeof line, "rendered %d frames (%.3f s of video at %s frames/s) in %.1f s", summary.frames,
                summary.duration_s, format_number(summary.fps).c_str(), summary.elapsed_s);
  std::cout << line;
  if (!request.options.video.empty()) std::cout << " to " << request.options.video.string();
  if (!request.options.frames_dir.empty()) std::cout << (request.options.video.empty() ? " to " : " and ")
                                                     << request.options.frames_dir.string() << "/";
  std::cout << "\n";
  return kExitOk;
}

}  // namespace

void register_render_command(CLI::App& parent, std::function<int()>& action) {
  auto request = std::make_shared<RenderRequest>();
  CLI::App* command = parent.add_subcommand("render", "Draw a run directory's recording to an MP4 video or PNG frames");
  command->add_option("run_dir", request->run_dir, "a run directory written by wiper run (docs/recording.md)")
      ->required()
      ->check(CLI::ExistingDirectory);
  command->add_option("--out", request->options.video, "the H.264 MP4 to write");
  command->add_option("--size", request->size, "frame size WIDTHxHEIGHT (even numbers)")->capture_default_str();
  command->add_option("--fps", request->options.fps, "video frame rate (default: the recording's)");
  std::string cameras;
  for (const std::string& name : render::camera_names()) cameras.append(cameras.empty() ? "" : ", ").append(name);
  command->add_option("--camera", request->options.camera, "the view: " + cameras)->capture_default_str();
  command->add_option("--frames", request->options.frames_dir, "also write every frame as a PNG into this directory");
  command->add_option("--antialias", request->antialias, "anti-aliasing: edge (a fast edge filter), msaa (4x multisampling) or none")
      ->capture_default_str();
  command->add_option("--models", request->options.models_dir, "the directory of the meshes (default: $WIPER_MODELS_DIR, else the installed share/wiper/models, else the source tree's models/)");
  command->add_flag("--quiet", request->quiet, "no progress bar");
  command->callback([&action, request] { action = [request] { return run_render(*request); }; });
}

}  // namespace wiper::cli

#pragma once
// `wiper render RUN_DIR --out FILE.mp4 [--size WxH] [--fps N] [--camera NAME]
// [--frames DIR]`: draws a run directory's recording (docs/recording.md)
// offscreen and encodes it to an H.264 MP4 through ffmpeg, and/or writes PNG
// frames. It reads the recording only; nothing is simulated again
// (docs/rendering.md). A malformed recording or option exits with 2, a failed
// renderer or encoder with 1.

#include <CLI/CLI.hpp>
#include <functional>

namespace wiper::cli {

void register_render_command(CLI::App& parent, std::function<int()>& action);

}  // namespace wiper::cli

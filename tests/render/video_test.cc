// The produced MP4 is valid: ffprobe reports H.264, the requested size, and a
// frame count equal to the video's duration times its frame rate, which is
// the number of output frames the recording asks for. And the encoder's
// failures are clear errors.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "core/parameter_error.h"
#include "render/ffmpeg_encoder.h"
#include "render/read_recording.h"
#include "render/render_error.h"
#include "render/render_run.h"
#include "synthetic_recording.h"

namespace wiper::render {
namespace {

std::string output_of(const std::string& command) {
  std::string out;
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  ::pclose(pipe);
  return out;
}

struct Probe {
  std::string codec;
  int width = 0, height = 0, frames = 0;
  double duration_s = 0, fps = 0;
};

Probe probe(const std::filesystem::path& video) {
  const nlohmann::json j = nlohmann::json::parse(output_of(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,width,height,nb_read_frames,duration,avg_frame_rate -of json '" + video.string() + "'"));
  const nlohmann::json& s = j.at("streams").at(0);
  Probe p;
  p.codec = s.at("codec_name").get<std::string>();
  p.width = s.at("width").get<int>();
  p.height = s.at("height").get<int>();
  p.frames = std::stoi(s.at("nb_read_frames").get<std::string>());
  p.duration_s = std::stod(s.at("duration").get<std::string>());
  const std::string rate = s.at("avg_frame_rate").get<std::string>();
  p.fps = std::stod(rate.substr(0, rate.find('/'))) / std::stod(rate.substr(rate.find('/') + 1));
  return p;
}

class VideoOutput : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = run_.write(test::fresh_render_directory("video")); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  test::SyntheticRun run_;
  std::filesystem::path dir_;
};

TEST_F(VideoOutput, FfprobeReportsCodecSizeAndFramesOfDurationTimesFps) {
  RenderOptions options;
  options.video = dir_ / "video.mp4";
  options.width = 320;
  options.height = 180;
  const RenderSummary summary = render_run_directory(dir_, options);
  EXPECT_EQ(summary.frames, run_.frames);  // the recording's own rate: one video frame per recorded frame
  const Probe p = probe(options.video);
  EXPECT_EQ(p.codec, "h264");
  EXPECT_EQ(p.width, 320);
  EXPECT_EQ(p.height, 180);
  EXPECT_DOUBLE_EQ(p.fps, 30);
  EXPECT_EQ(p.frames, run_.frames);
  EXPECT_NEAR(p.duration_s * p.fps, p.frames, 0.05);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "video.mp4.partial"));
}

TEST_F(VideoOutput, AnotherFrameRateResamplesTheRecordedFrames) {
  RenderOptions options;
  options.video = dir_ / "video60.mp4";
  options.width = 160;
  options.height = 90;
  options.fps = 60;
  const RenderSummary summary = render_run_directory(dir_, options);
  // 0.6 s of recording at 60 frames/s: 37 frames, each recorded frame shown twice but the last.
  EXPECT_EQ(summary.frames, 37);
  const Probe p = probe(options.video);
  EXPECT_EQ(p.frames, 37);
  EXPECT_NEAR(p.duration_s * 60, 37, 0.05);
  const std::vector<int> shown = output_frames(read_recording(dir_), 60);
  EXPECT_EQ(shown[1], 0);
  EXPECT_EQ(shown[2], 1);
  EXPECT_EQ(shown.back(), run_.frames - 1);
}

TEST_F(VideoOutput, SameRecordingSameVideoBytes) {
  RenderOptions options;
  options.width = 160;
  options.height = 90;
  const auto bytes = [&](const char* name) {
    options.video = dir_ / name;
    render_run_directory(dir_, options);
    std::ifstream in(options.video, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string first = bytes("a.mp4");
  EXPECT_FALSE(first.empty());
  EXPECT_EQ(first, bytes("b.mp4"));
}

TEST_F(VideoOutput, PngFramesOnRequest) {
  RenderOptions options;
  options.frames_dir = dir_ / "frames";
  options.width = 160;
  options.height = 90;
  options.fps = 10;
  EXPECT_EQ(render_run_directory(dir_, options).frames, 7);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "frames" / "frame_000000.png"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "frames" / "frame_000006.png"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "frames" / "frame_000007.png"));
}

TEST_F(VideoOutput, MissingFfmpegIsAClearError) {
  RenderOptions options;
  options.video = dir_ / "video.mp4";
  options.width = 160;
  options.height = 90;
  options.ffmpeg = "ffmpeg-that-is-not-installed";
  try {
    render_run_directory(dir_, options);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("'ffmpeg-that-is-not-installed' was not found"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(options.video));
}

TEST_F(VideoOutput, FailingFfmpegIsAClearErrorAndLeavesNoVideo) {
  // `false` starts, reads nothing and exits 1: the frames cannot be delivered.
  RenderOptions options;
  options.video = dir_ / "video.mp4";
  options.width = 160;
  options.height = 90;
  options.ffmpeg = "false";
  try {
    render_run_directory(dir_, options);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("exit status 1"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(options.video));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "video.mp4.partial"));
}

TEST_F(VideoOutput, BadOptionsAreRefusedBeforeAnythingIsDrawn) {
  RenderOptions options;
  options.video = dir_ / "video.mp4";
  options.width = 321;
  EXPECT_THROW(validate(options), ParameterError);
  options.width = 320;
  options.camera = "side";
  EXPECT_THROW(validate(options), ParameterError);
  options.camera = "tilt";
  options.fps = -1;
  EXPECT_THROW(validate(options), ParameterError);
  options.fps = 0;
  options.video.clear();
  EXPECT_THROW(validate(options), ParameterError);
}

}  // namespace
}  // namespace wiper::render

// `wiper render` end to end: a video and PNG frames from a run directory,
// and the exit codes and messages of refused input.

#include <gtest/gtest.h>

#include "../cli/run_wiper.h"
#include "synthetic_recording.h"

namespace wiper::test {
namespace {

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = SyntheticRun().write(fresh_render_directory("cli")); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(RenderCli, WritesTheVideoAndFramesAndSaysSo) {
  const auto video = dir_ / "out" / "run.mp4";
  const CommandResult r = run_wiper("render " + dir_.string() + " --out " + video.string() +
                                    " --size 320x180 --camera tilt --frames " + (dir_ / "frames").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("rendered 19 frames (0.633 s of video at 30 frames/s)"), std::string::npos) << r.out;
  EXPECT_GT(std::filesystem::file_size(video), 1000u);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "frames" / "frame_000018.png"));
  EXPECT_EQ(r.err.find("render ["), std::string::npos) << "no progress bar when stderr is not a terminal";
}

TEST_F(RenderCli, MalformedRecordingExitsWithTwoAndItsLocation) {
  std::ofstream(dir_ / "impacts.csv") << "source,k,t_s\n";
  const CommandResult r = run_wiper("render " + dir_.string() + " --out " + (dir_ / "v.mp4").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("impacts.csv:1: the header is \"source,k,t_s\", without arm"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "v.mp4"));
}

TEST_F(RenderCli, BadOptionsExitWithTwo) {
  const std::string base = "render " + dir_.string() + " --out " + (dir_ / "v.mp4").string();
  CommandResult r = run_wiper(base + " --size 321x180");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--size"), std::string::npos) << r.err;
  r = run_wiper(base + " --size big");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("WIDTHxHEIGHT"), std::string::npos) << r.err;
  r = run_wiper(base + " --camera side");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("table, tilt"), std::string::npos) << r.err;
  r = run_wiper("render " + dir_.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--out FILE.mp4"), std::string::npos) << r.err;
  r = run_wiper("render " + (dir_ / "nowhere").string() + " --out x.mp4");
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace wiper::test

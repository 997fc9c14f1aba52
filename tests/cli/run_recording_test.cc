// `wiper run` on the physics plant and the period-two orbit, end to end: the
// recording (trajectory.csv at the frame rate, recording.json, the ghost),
// byte-identical repeats of every output, and what happens when the output
// cannot be written (a directory that cannot exist, a disk that fills up).

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_directory_reading.h"
#include "run_wiper.h"

namespace wiper::test {
namespace {

using nlohmann::json;

struct Frame {
  double t_s, x, y, spin, arm0, arm1, ghost_x, ghost_y;
};

std::vector<Frame> frames(const std::filesystem::path& dir) {
  std::istringstream csv(read_text(dir / "trajectory.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "frame,t_s,x_m,y_m,vx_mps,vy_mps,spin_rad,arm0,arm1,ghost_x_m,ghost_y_m");
  std::vector<Frame> out;
  while (std::getline(csv, line)) {
    std::vector<double> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(std::stod(cell));
    EXPECT_EQ(cells.size(), 11u) << line;
    if (cells.size() != 11u) break;
    out.push_back({cells[1], cells[2], cells[3], cells[6], cells[7], cells[8], cells[9], cells[10]});
  }
  return out;
}

json run_ok(const std::string& arguments) {
  const CommandResult result = run_wiper("run " + arguments + " --json");
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
  return json::parse(result.out);
}

constexpr double kHalfPeriod_s = 1.0 / 1.1;  // pi / omega at omega = 1.1 pi rad/s

// Full mode: finite-mass arms, friction 0.3; the orbit still attracts the
// thrown puck, and the frictional impacts spin it.
TEST(WiperRunPhysics, FullModePeriodOneStabilisesAndRecordsEveryFrame) {
  const auto dir = fresh_directory("run-physics");
  const json summary = run_ok(bundled("wiper_period_one_physics") + " --out " + dir.string());
  EXPECT_EQ(summary["outcome"], "stabilised");
  const auto impacts = true_impacts(dir);
  ASSERT_GE(impacts.size(), 60u);
  for (size_t k = impacts.size() - 20; k < impacts.size(); ++k)
    EXPECT_NEAR((impacts[k].t_s - impacts[k - 1].t_s) / kHalfPeriod_s, 1.0, 0.005) << "impact " << k + 1;
  const json recording = json::parse(read_text(dir / "recording.json"));
  EXPECT_EQ(recording["format"], "wiper-recording");
  EXPECT_EQ(recording["ghost"], "exact-planar");
  EXPECT_EQ(recording["geometry"]["arm_length_m"].get<double>(), 1.2);
  // 60 s at 30 frames per second, both ends included, each frame on its tick.
  const auto recorded = frames(dir);
  ASSERT_EQ(recorded.size(), 1801u);
  EXPECT_EQ(recording["frames"].get<size_t>(), recorded.size());
  for (size_t i = 0; i < recorded.size(); i += 97)
    EXPECT_NEAR(recorded[i].t_s, 0.72 + static_cast<double>(i) / 30.0, 1e-3 + 1e-9) << "frame " << i;
  EXPECT_GT(std::abs(recorded.back().spin), 1e-3) << "friction at oblique impacts spins the puck";
  for (const char* file : {"flights.png", "impact_positions.svg", "arms.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
  std::filesystem::remove_all(dir);
}

// Ideal mode is the exact planar model, so the ghost (the exact planar model
// driven by the same commands) and the puck coincide.
TEST(WiperRunPhysics, IdealModeGhostIsThePuck) {
  const auto dir = fresh_directory("run-ideal");
  run_ok(bundled("wiper_period_one_physics") + " --set plant.physics_mode=ideal --set stop.duration_s=20 --out " +
         dir.string());
  const auto recorded = frames(dir);
  ASSERT_EQ(recorded.size(), 601u);
  double worst = 0;
  for (const Frame& f : recorded) worst = std::max(worst, std::hypot(f.x - f.ghost_x, f.y - f.ghost_y));
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(std::abs(recorded.back().spin), 1e-5);  // frictionless: only round-off turns it
  std::filesystem::remove_all(dir);
}

// Section 6.6.2's period-two at the lab's point: the two flights alternate as
// (6.44) and (6.37) predict.
TEST(WiperRunPhysics, PeriodTwoAlternatesTheOrbitsTwoFlights) {
  const auto dir = fresh_directory("run-period-two");
  const json summary = run_ok(bundled("wiper_period_two_open_loop") + " --out " + dir.string());
  EXPECT_EQ(summary["outcome"], "stabilised");
  const json& steady = summary["steady_state"];
  for (int edge = 0; edge < 2; ++edge) {
    EXPECT_NEAR(steady["flight_after_mean_s"][edge].get<double>(),
                steady["predicted_flight_after_s"][edge].get<double>(), 2e-5);
    EXPECT_NEAR(steady["position_mean_m"][edge].get<double>(), steady["predicted_position_m"][edge].get<double>(),
                1e-4);
  }
  EXPECT_GT(steady["flight_after_mean_s"][1].get<double>() / steady["flight_after_mean_s"][0].get<double>(), 2.0);
  std::filesystem::remove_all(dir);
}

TEST(WiperRunPhysics, SameScenarioSameBytesInEveryOutput) {
  const auto first = fresh_directory("run-bytes-a"), second = fresh_directory("run-bytes-b");
  const std::string scenario = bundled("wiper_period_one_physics") + " --set stop.duration_s=15";
  run_ok(scenario + " --out " + first.string());
  run_ok(scenario + " --out " + second.string());
  size_t compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(first)) {
    const auto name = entry.path().filename();
    EXPECT_EQ(read_text(entry.path()), read_text(second / name)) << name;
    ++compared;
  }
  EXPECT_GE(compared, 14u);  // scenario, impacts, recording, trajectory, summary, 3 plots x (gp, png, svg)
  std::filesystem::remove_all(first);
  std::filesystem::remove_all(second);
}

// --video renders the run directory's recording (and makes sure there is
// one): an H.264 MP4 with one frame per recorded frame.
TEST(WiperRunPhysics, VideoIsRenderedFromTheRecording) {
  const auto dir = fresh_directory("run-video");
  const auto video = dir / "run.mp4";
  run_ok(bundled("wiper_period_one_physics") + " --set stop.duration_s=4 --set 'output.write=[impacts, summary]'" +
         " --out " + dir.string() + " --video " + video.string());
  ASSERT_TRUE(std::filesystem::exists(dir / "trajectory.csv"));
  const size_t recorded = frames(dir).size();
  EXPECT_EQ(recorded, 121u);  // 4 s at 30 frames per second, both ends
  const std::string probe = "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                            "stream=codec_name,width,height,nb_read_frames -of csv=p=0 " + video.string();
  std::FILE* pipe = ::popen(probe.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char line[256] = {};
  ASSERT_NE(std::fgets(line, sizeof line, pipe), nullptr);
  ::pclose(pipe);
  EXPECT_EQ(std::string(line), "h264,1280,720," + std::to_string(recorded) + "\n");
  std::filesystem::remove_all(dir);
}

TEST(WiperRunOutput, AnImpossibleDirectoryIsRefusedBeforeTheRun) {
  const auto parent = fresh_directory("run-not-a-dir");
  std::filesystem::create_directories(parent);
  { std::ofstream(parent / "file") << "x"; }
  const CommandResult result =
      run_wiper("run " + bundled("wiper_period_one_physics") + " --out " + (parent / "file" / "run").string());
  EXPECT_EQ(result.exit_code, 1) << result.out << result.err;
  EXPECT_NE(result.err.find("cannot create directory " + (parent / "file" / "run").string()), std::string::npos)
      << result.err;
  EXPECT_EQ(result.out, "");
  std::filesystem::remove_all(parent);
}

// A disk that fills up mid-run: the file size limit makes every write past
// 64 KiB fail, as a full disk would. The error names the file; what was
// written before is whole, and nothing half-written sits under a final name.
TEST(WiperRunOutput, AFullDiskLeavesNoHalfWrittenFile) {
  const auto dir = fresh_directory("run-full-disk");
  const std::string command = "sh -c 'trap \"\" XFSZ; ulimit -f 64; exec " + std::string(WIPER_EXECUTABLE) +
                              " run " + bundled("wiper_period_one_physics") + " --out " + dir.string() +
                              "' 2>&1";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[4096];
  for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
  const int status = ::pclose(pipe);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1) << output;
  // trajectory.csv (1801 frames, about 400 kB) is the first file too large.
  EXPECT_NE(output.find("cannot write " + (dir / "trajectory.csv").string()), std::string::npos) << output;
  EXPECT_FALSE(std::filesystem::exists(dir / "trajectory.csv"));
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos) << entry.path();
  // The impacts written before are complete: every row of every impact.
  EXPECT_EQ(true_impacts(dir).size(), 66u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace wiper::test

// `wiper report` end to end, without a browser: the page written by default
// by `wiper run` (and not with --no-report), its size for the main job,
// refusals of bad directories naming the file and the line, and no
// half-written page under the final name.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "cli/run_wiper.h"

namespace wiper::test {
namespace {

namespace fs = std::filesystem;

std::string scenario(const std::string& name) { return std::string(WIPER_SOURCE_DIR) + "/scenarios/" + name + ".yaml"; }

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

bool has_partial_files(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename().string().find(".partial") != std::string::npos) return true;
  return false;
}

// A short run of the main job's scenario, made once per process and removed at its end.
struct ShortRun {
  fs::path dir = fresh_directory("report-short-run");
  ShortRun() {
    const CommandResult r =
        run_wiper("run " + scenario("wiper_period_one_physics") + " --set stop.duration_s=6 --out " + dir.string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  ~ShortRun() { fs::remove_all(dir); }
};

const fs::path& short_run() {
  static const ShortRun run;
  return run.dir;
}

fs::path copy_of_short_run(const std::string& name) {
  const fs::path copy = fresh_directory(name);
  fs::copy(short_run(), copy, fs::copy_options::recursive);
  return copy;
}

TEST(WiperReport, RunWritesTheReportByDefaultAndNotWithNoReport) {
  const fs::path& dir = short_run();
  ASSERT_TRUE(fs::exists(dir / "report.html"));
  const std::string page = read_text(dir / "report.html");
  EXPECT_NE(page.find("id=\"player-canvas\""), std::string::npos);
  EXPECT_NE(page.find("data-key=\"steady_state.flight_mean_s\""), std::string::npos);
  // Offline: no external script, style sheet or font.
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  EXPECT_EQ(page.find("http://www.w3.org/1999/xhtml"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  const fs::path quiet = fresh_directory("report-no-report");
  const CommandResult r = run_wiper("run " + scenario("wiper_period_one_physics") + " --set stop.duration_s=2 --no-report --out " + quiet.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(quiet / "report.html"));
  fs::remove_all(quiet);
}

TEST(WiperReport, ReportCommandRewritesTheSamePage) {
  const fs::path dir = copy_of_short_run("report-again");
  const std::string before = read_text(dir / "report.html");
  const CommandResult r = run_wiper("report " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("report (run): " + (dir / "report.html").string()), std::string::npos) << r.out;
  EXPECT_EQ(read_text(dir / "report.html"), before);
  fs::remove_all(dir);
}

// The main job (60 s at 30 frames/s) without its video: under 2 MB.
TEST(WiperReport, MainJobsReportIsUnderTwoMegabytes) {
  const fs::path dir = fresh_directory("report-main-job");
  const CommandResult r = run_wiper("run " + scenario("wiper_period_one_physics") + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto bytes = fs::file_size(dir / "report.html");
  std::printf("main job's report.html: %ju bytes\n", static_cast<std::uintmax_t>(bytes));
  EXPECT_LT(bytes, 2u * 1024 * 1024);
  fs::remove_all(dir);
}

TEST(WiperReport, RefusesADirectoryThatIsNoneOfTheThree) {
  const fs::path dir = fresh_directory("report-none");
  fs::create_directories(dir);
  write_text(dir / "notes.txt", "not a run\n");
  const CommandResult r = run_wiper("report " + dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir.string() + ": neither a run, a compare nor a sweep directory"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "report.html"));
  const CommandResult missing = run_wiper("report " + (dir / "absent").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("absent: not a directory"), std::string::npos) << missing.err;
  fs::remove_all(dir);
}

// A malformed file: the error names it and its line, and the page already
// there is left as it was (nothing half-written under report.html).
void expect_refused_keeping_the_page(const fs::path& dir, const std::string& expected_error) {
  write_text(dir / "report.html", "previous page\n");
  const CommandResult r = run_wiper("report " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find(expected_error), std::string::npos) << r.err;
  EXPECT_EQ(read_text(dir / "report.html"), "previous page\n");
  EXPECT_FALSE(has_partial_files(dir));
}

TEST(WiperReport, MalformedSummaryIsRefusedAtItsLine) {
  const fs::path dir = copy_of_short_run("report-bad-summary");
  std::string summary = read_text(dir / "summary.json");
  const size_t at = summary.find("\"true_impacts\"");
  ASSERT_NE(at, std::string::npos);
  const int line = 1 + static_cast<int>(std::count(summary.begin(), summary.begin() + static_cast<long>(at), '\n'));
  summary.replace(at, 14, "\"true_impacts\": \"many\", \"x\"");
  write_text(dir / "summary.json", summary);
  expect_refused_keeping_the_page(dir, (dir / "summary.json").string() + ":" + std::to_string(line) +
                                           ": key true_impacts: \"many\" is not a number");
  write_text(dir / "summary.json", "{\n  \"outcome\": \"lost\",\n  oops\n}\n");
  expect_refused_keeping_the_page(dir, (dir / "summary.json").string() + ":3: not valid JSON");
  fs::remove_all(dir);
}

TEST(WiperReport, MalformedTrajectoryIsRefusedAtItsLine) {
  const fs::path dir = copy_of_short_run("report-bad-trajectory");
  std::string trajectory = read_text(dir / "trajectory.csv");
  // Line 5 (the fourth frame): its x_m made unreadable.
  size_t start = 0;
  for (int line = 1; line < 5; ++line) start = trajectory.find('\n', start) + 1;
  const size_t first_comma = trajectory.find(',', start), second_comma = trajectory.find(',', first_comma + 1);
  trajectory.insert(second_comma + 1, 1, 'x');
  write_text(dir / "trajectory.csv", trajectory);
  expect_refused_keeping_the_page(dir, (dir / "trajectory.csv").string() + ":5: column x_m: \"x");
  fs::remove_all(dir);
}

TEST(WiperReport, MalformedImpactsAndRecordingAreRefusedAtTheirLines) {
  const fs::path dir = copy_of_short_run("report-bad-impacts");
  const std::string impacts = read_text(dir / "impacts.csv");
  write_text(dir / "impacts.csv", impacts + "true,99\n");
  const int lines = static_cast<int>(std::count(impacts.begin(), impacts.end(), '\n')) + 1;
  expect_refused_keeping_the_page(dir, (dir / "impacts.csv").string() + ":" + std::to_string(lines) + ": 2 cells");
  write_text(dir / "impacts.csv", impacts);
  std::string recording = read_text(dir / "recording.json");
  const size_t plant = recording.find("\"plant\": \"wiper\"");
  ASSERT_NE(plant, std::string::npos);
  const int line = 1 + static_cast<int>(std::count(recording.begin(), recording.begin() + static_cast<long>(plant), '\n'));
  recording.replace(plant, 16, "\"plant\": \"juggler\"");
  write_text(dir / "recording.json", recording);
  expect_refused_keeping_the_page(dir, (dir / "recording.json").string() + ":" + std::to_string(line) +
                                           ": key plant: \"juggler\"");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wiper::test

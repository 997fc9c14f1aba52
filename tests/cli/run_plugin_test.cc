// `wiper run` with a controller plugin in its own process (controller.isolation:
// process, the default): a plugin that crashes or blocks ends the run as a
// controller fault, named, with everything recorded so far written and the
// fault's exit code; a plugin that works gives the same bytes as in process.

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_directory_reading.h"
#include "run_wiper.h"

namespace wiper::test {
namespace {

using nlohmann::json;

constexpr int kExitControllerFault = 1;  // cli/exit_codes.h's kExitFailure

// A puck thrown between arms that the faulty plugin holds at rest, pivots
// together so that it cannot fall between them: it bounces from 0.55 s on,
// three impacts before the fault at tick 1000.
std::filesystem::path faulty_scenario(const std::filesystem::path& dir, const std::string& fault,
                                      const std::string& more = "") {
  std::filesystem::create_directories(dir);
  const auto file = dir / "scenario-in.yaml";
  std::ofstream(file) << "name: faulty-plugin\n"
                      << "plant: {kind: wiper, backend: exact-planar, theta_deg: 40, pivot_separation_m: 0}\n"
                      << "controller:\n"
                      << "  plugin: " << WIPER_FAULTY_PLUGIN << "\n"
                      << more << "  parameters: {fault: " << fault << ", during: tick, at: '1000'}\n"
                      << "initial: {throw: {position_m: [0.05, 0.45]}}\n"
                      << "stop: {duration_s: 2}\n"
                      << "output: {write: [impacts, detections, summary, trajectory]}\n";
  return file;
}

struct FaultyRun {
  CommandResult result;
  json summary;
  double wall_s = 0;
};

FaultyRun run_faulty(const std::filesystem::path& dir, const std::string& fault, const std::string& more = "") {
  const auto file = faulty_scenario(dir, fault, more);
  const auto start = std::chrono::steady_clock::now();
  FaultyRun run;
  run.result = run_wiper("run " + file.string() + " --out " + (dir / "out").string());
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.summary = json::parse(read_text(dir / "out" / "summary.json"));
  return run;
}

// What a controller fault keeps: the resolved scenario, the impacts up to the
// fault (counted in the summary too), the recording, and the fault itself.
void expect_fault_kept(const std::filesystem::path& out, const FaultyRun& run, const std::string& reason) {
  EXPECT_EQ(run.result.exit_code, kExitControllerFault) << run.result.out << run.result.err;
  EXPECT_EQ(run.summary["outcome"], "fault");
  EXPECT_EQ(run.summary["loop_outcome"], "controller-fault");
  const std::string summary_reason = run.summary["reason"].get<std::string>();
  EXPECT_NE(summary_reason.find(reason), std::string::npos) << summary_reason;
  EXPECT_NE(run.result.out.find("run faulty-plugin: fault ("), std::string::npos) << run.result.out;
  EXPECT_NE(run.result.out.find(reason), std::string::npos) << run.result.out;
  EXPECT_NEAR(run.summary["end_time_s"].get<double>(), 0.999, 1e-9);  // the 1000th tick
  const auto impacts = true_impacts(out);
  EXPECT_EQ(impacts.size(), 3u);
  EXPECT_EQ(run.summary["true_impacts"].get<std::size_t>(), impacts.size());
  for (const char* file : {"scenario.yaml", "impacts.csv", "trajectory.csv", "recording.json"})
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
  EXPECT_NE(read_text(out / "scenario.yaml").find("isolation: process"), std::string::npos);
}

TEST(WiperRunPlugin, ACrashingPluginIsAControllerFaultNamingTheSignal) {
  const auto dir = fresh_directory("plugin-crash");
  // A generous call timeout: under AddressSanitizer the plugin's process
  // spends seconds writing its SEGV report before it aborts, and that must
  // still read as a crash, not as a plugin that blocks.
  const FaultyRun run = run_faulty(dir, "crash", "  call_timeout_s: 30\n");
  // Under AddressSanitizer the plugin's process reports the SEGV and aborts instead.
  const std::string reason = run.summary["reason"].get<std::string>();
  const bool sanitized = reason.find("killed by signal 6") != std::string::npos ||
                         reason.find("exited with status") != std::string::npos;
  expect_fault_kept(dir / "out", run,
                    sanitized ? "died in on_tick: its process"
                              : "died in on_tick: its process killed by signal 11 (Segmentation fault)");
  std::filesystem::remove_all(dir);
}

TEST(WiperRunPlugin, ABlockingPluginIsAControllerFaultAfterTheCallTimeout) {
  const auto dir = fresh_directory("plugin-block");
  const FaultyRun run = run_faulty(dir, "block", "  call_timeout_s: 0.2\n");
  expect_fault_kept(dir / "out", run, "did not answer on_tick within 0.2 s: its process was killed");
  EXPECT_LT(run.wall_s, 5.0);  // the timeout, the child's end and the rest of the run
  std::filesystem::remove_all(dir);
}

TEST(WiperRunPlugin, APluginThatCrashesWhileLoadingIsRefusedBeforeTheRun) {
  const auto dir = fresh_directory("plugin-crash-at-load");
  std::filesystem::create_directories(dir);
  const auto file = dir / "scenario-in.yaml";
  std::ofstream(file) << "plant: {kind: wiper, backend: exact-planar, theta_deg: 40}\n"
                      << "controller:\n  plugin: " << WIPER_FAULTY_PLUGIN << "\n"
                      << "  parameters: {fault: crash, during: create}\n"
                      << "initial: {throw: {position_m: [0.05, 0.45]}}\nstop: {duration_s: 1}\n";
  const CommandResult result = run_wiper("run " + file.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(result.exit_code, 2) << result.out << result.err;
  EXPECT_NE(result.err.find(file.string() + ":3:11: controller.plugin: "), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("its plugin host died while loading it"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  std::filesystem::remove_all(dir);
}

TEST(WiperRunPlugin, AWellBehavedPluginGivesTheSameBytesInItsOwnProcessAsInProcess) {
  const auto dir = fresh_directory("plugin-same");
  std::filesystem::create_directories(dir);
  const auto file = dir / "scenario-in.yaml";
  std::ofstream(file) << "name: example-plugin\n"
                      << "plant: {kind: wiper, backend: exact-planar, theta_deg: 40, pivot_separation_m: 0}\n"
                      << "controller:\n  plugin: " << WIPER_EXAMPLE_PLUGIN << "\n"
                      << "  parameters: {amplitude: '0.157', omega_radps: '3.4557519189487724'}\n"
                      << "initial: {throw: {position_m: [0.05, 0.45]}}\nstop: {duration_s: 2.5}\n"
                      << "output: {write: [impacts, detections, summary, trajectory]}\n";
  for (const char* isolation : {"process", "in-process"}) {
    const CommandResult result = run_wiper("run " + file.string() + " --set controller.isolation=" + isolation +
                                           " --out " + (dir / isolation).string());
    EXPECT_EQ(result.exit_code, 0) << isolation << ": " << result.out << result.err;
  }
  ASSERT_GE(true_impacts(dir / "process").size(), 10u);  // 12 in 2.5 s
  for (const char* output : {"impacts.csv", "trajectory.csv", "summary.json"})
    EXPECT_EQ(read_text(dir / "process" / output), read_text(dir / "in-process" / output)) << output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace wiper::test

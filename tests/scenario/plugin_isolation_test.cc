// controller.isolation and controller.call_timeout_s: where a plugin runs and
// how long its process is given per call. Read for a plugin only, refused
// with their location on a built-in or with a bad value, and written back
// into the resolved scenario so that it loads to the same Scenario.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "controllers/plugin_host.h"
#include "scenario/loader.h"
#include "scenario/writer.h"

namespace wiper::scenario {
namespace {

namespace fs = std::filesystem;
using controllers::PluginIsolation;

const fs::path kDir = WIPER_SCENARIO_TEST_DIR;
// Any existing file passes the load: only check_runnable loads a plugin.
const std::string kPlugin = (kDir / "CMakeLists.txt").string();

// A scenario file whose controller section is `controller` (its lines
// indented by two spaces, starting at line 3 of the file).
fs::path write_scenario(const std::string& name, const std::string& controller) {
  const fs::path file = fs::temp_directory_path() / ("wiper-isolation-" + name + ".yaml");
  std::ofstream(file) << "plant: {kind: wiper, backend: exact-planar, theta_deg: 40}\n"
                      << "controller:\n"
                      << controller << "initial: {throw: {position_m: [0.05, 0.45]}}\n"
                      << "stop: {duration_s: 1}\n";
  return file;
}

Scenario load_text(const std::string& name, const std::string& controller) {
  const fs::path file = write_scenario(name, controller);
  const Scenario s = load_scenario(file);
  fs::remove(file);
  return s;
}

// The refusal, with the temporary file's path replaced by "FILE".
std::string refusal_of(const std::string& name, const std::string& controller) {
  const fs::path file = write_scenario(name, controller);
  std::string message = "accepted";
  try {
    load_scenario(file);
  } catch (const ScenarioError& error) {
    message = error.what();
    if (message.rfind(file.string(), 0) == 0) message.replace(0, file.string().size(), "FILE");
  }
  fs::remove(file);
  return message;
}

std::string plugin_lines(const std::string& more) { return "  plugin: " + kPlugin + "\n" + more; }

Scenario reload(const Scenario& scenario) {
  const fs::path file = fs::temp_directory_path() / "wiper-isolation-reload.yaml";
  std::ofstream(file) << to_yaml(scenario);
  const Scenario again = load_scenario(file);
  fs::remove(file);
  return again;
}

TEST(PluginIsolation, APluginRunsInItsOwnProcessByDefaultWithTheHostsTimeout) {
  const Scenario s = load_text("default", plugin_lines(""));
  EXPECT_EQ(s.controller.isolation, PluginIsolation::kProcess);
  EXPECT_EQ(s.controller.call_timeout_s, controllers::PluginHostOptions{}.call_timeout_s);
  const controllers::ControllerSpec spec = controller_spec(s);
  EXPECT_EQ(spec.plugin_launch.isolation, PluginIsolation::kProcess);
  EXPECT_EQ(spec.plugin_launch.host.call_timeout_s, controllers::PluginHostOptions{}.call_timeout_s);
}

TEST(PluginIsolation, GoodValuesAreReadAndReachTheControllerSpec) {
  const Scenario process = load_text("process", plugin_lines("  isolation: process\n  call_timeout_s: 0.25\n"));
  EXPECT_EQ(process.controller.isolation, PluginIsolation::kProcess);
  EXPECT_EQ(process.controller.call_timeout_s, 0.25);
  EXPECT_EQ(controller_spec(process).plugin_launch.host.call_timeout_s, 0.25);
  const Scenario longest = load_text("longest", plugin_lines("  call_timeout_s: 3600\n"));
  EXPECT_EQ(longest.controller.call_timeout_s, 3600.0);
  const Scenario in_process = load_text("in-process", plugin_lines("  isolation: in-process\n"));
  EXPECT_EQ(in_process.controller.isolation, PluginIsolation::kInProcess);
  EXPECT_EQ(controller_spec(in_process).plugin_launch.isolation, PluginIsolation::kInProcess);
}

TEST(PluginIsolation, BadValuesAreRefusedAtTheValue) {
  EXPECT_EQ(refusal_of("sandbox", plugin_lines("  isolation: sandbox\n")),
            "FILE:4:14: controller.isolation: got 'sandbox'; expected one of: process, in-process");
  EXPECT_EQ(refusal_of("underscore", plugin_lines("  isolation: in_process\n")),
            "FILE:4:14: controller.isolation: got 'in_process'; expected one of: process, in-process; "
            "did you mean in-process?");
  EXPECT_EQ(refusal_of("map", plugin_lines("  isolation: {kind: process}\n")),
            "FILE:4:14: controller.isolation: got a map; expected one of: process, in-process");
  for (const char* timeout : {"0", "-1", "3601", "1e9"})
    EXPECT_EQ(refusal_of("timeout", plugin_lines(std::string("  call_timeout_s: ").append(timeout).append("\n"))),
              std::string("FILE:4:19: controller.call_timeout_s: ")
                  .append(timeout)
                  .append(" is out of range; expected a number in (0, 3600] s"));
  for (const char* timeout : {".inf", "nan", "'1'", "soon"}) {
    const std::string message =
        refusal_of("not-a-number", plugin_lines(std::string("  call_timeout_s: ").append(timeout).append("\n")));
    EXPECT_EQ(message.rfind("FILE:4:19: controller.call_timeout_s: got ", 0), 0u) << message;
    EXPECT_NE(message.find("; expected a number in (0, 3600] s"), std::string::npos) << message;
  }
}

TEST(PluginIsolation, BothKeysAreRefusedOnABuiltInController) {
  const std::string builtin = "  name: sinusoidal\n  parameters: {amplitude_deg: 9, omega_radps: 3.4}\n";
  EXPECT_EQ(refusal_of("builtin", builtin + "  isolation: process\n"),
            "FILE:5:3: controller.isolation: applies only to controller.plugin; "
            "expected controller.plugin, or no isolation for a built-in controller");
  EXPECT_EQ(refusal_of("builtin-timeout", builtin + "  call_timeout_s: 0.5\n"),
            "FILE:5:3: controller.call_timeout_s: applies only to controller.plugin; "
            "expected controller.plugin, or no call_timeout_s for a built-in controller");
}

TEST(PluginIsolation, ATimeoutIsRefusedForAnInProcessPlugin) {
  EXPECT_EQ(refusal_of("in-process-timeout", plugin_lines("  isolation: in-process\n  call_timeout_s: 0.5\n")),
            "FILE:5:3: controller.call_timeout_s: applies only to isolation: process; "
            "expected isolation: process, or no call_timeout_s (an in-process plugin is never timed out)");
}

TEST(PluginIsolation, StrictKeyCheckingKnowsTheKeys) {
  EXPECT_EQ(refusal_of("misspelt", plugin_lines("  isolaton: process\n")).rfind(
                "FILE:4:3: controller.isolaton: unknown key; expected one of: name, plugin, isolation, ", 0),
            0u);
  const std::string message = refusal_of("misspelt-timeout", plugin_lines("  call_timeout: 2\n"));
  EXPECT_NE(message.find("did you mean call_timeout_s?"), std::string::npos) << message;
}

TEST(PluginIsolation, OverridesAreCheckedLikeTheFile) {
  const fs::path file = write_scenario("override", plugin_lines(""));
  const Scenario s = load_scenario(file, {{"controller.isolation=in-process"}, false});
  EXPECT_EQ(s.controller.isolation, PluginIsolation::kInProcess);
  try {
    load_scenario(file, {{"controller.call_timeout_s=0"}, false});
    ADD_FAILURE() << "accepted";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(std::string(error.what()),
              "--set controller.call_timeout_s=0: controller.call_timeout_s: 0 is out of range; "
              "expected a number in (0, 3600] s");
  }
  fs::remove(file);
}

TEST(PluginIsolation, TheResolvedScenarioWritesTheKeysWhereTheyApplyAndLoadsBack) {
  const Scenario process = load_text("write-process", plugin_lines("  call_timeout_s: 0.37\n"));
  const std::string text = to_yaml(process);
  EXPECT_NE(text.find("  isolation: process\n  call_timeout_s: 0.37\n"), std::string::npos) << text;
  const Scenario process_again = reload(process);
  EXPECT_TRUE(process == process_again);
  EXPECT_EQ(to_yaml(process_again), text);

  const Scenario in_process = load_text("write-in-process", plugin_lines("  isolation: in-process\n"));
  const std::string in_text = to_yaml(in_process);
  EXPECT_NE(in_text.find("  isolation: in-process\n"), std::string::npos) << in_text;
  EXPECT_EQ(in_text.find("call_timeout_s"), std::string::npos) << in_text;
  EXPECT_TRUE(in_process == reload(in_process));

  const Scenario builtin = load_text("write-builtin", "  name: sinusoidal\n  parameters: {amplitude_deg: 9, omega_radps: 3.4}\n");
  const std::string builtin_text = to_yaml(builtin);
  EXPECT_EQ(builtin_text.find("isolation:"), std::string::npos) << builtin_text;
  EXPECT_EQ(builtin_text.find("call_timeout_s"), std::string::npos) << builtin_text;
  EXPECT_TRUE(builtin == reload(builtin));
}

}  // namespace
}  // namespace wiper::scenario

// ABI-2 plugins through the wiper program: `wiper control list --plugin`
// lists one like a built-in; a scenario names one by path or by name
// (WIPER_PLUGIN_PATH); its parameters are refused exactly as a built-in's,
// at their file:line:column; a plugin that does not apply to the plant, and a
// malformed parameter table, are refused before the run.
#include <gtest/gtest.h>

#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_wiper.h"

namespace wiper::test {
namespace {

namespace fs = std::filesystem;

fs::path write_scenario(const fs::path& dir, const std::string& plant, const std::string& controller,
                        const std::string& initial = "{throw: {position_m: [0.05, 0.45]}}") {
  fs::create_directories(dir);
  const fs::path file = dir / "scenario.yaml";
  std::ofstream(file) << "name: abi2\n"                                  // line 1
                      << "plant: " << plant << "\n"                      // line 2
                      << "controller:\n"                                 // line 3
                      << controller                                      // from line 4
                      << "initial: " << initial << "\n"
                      << "stop: {duration_s: 1.5}\n"
                      << "output: {write: [summary, impacts]}\n";
  return file;
}

const std::string kWiperPlant = "{kind: wiper, backend: exact-planar, theta_deg: 40, pivot_separation_m: 0}";

TEST(PluginAbi2Cli, ControlListDescribesAPluginLikeABuiltIn) {
  const CommandResult text = run_wiper(std::string("control list --plugin ") + WIPER_ADAPTER_PLUGIN);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("adapter-sinusoid (square-wedge, wiper): plugin "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("omega_radps  30       [0.1, 1000]  rad/s  angular frequency omega"), std::string::npos)
      << text.out;
  const CommandResult json = run_wiper(std::string("control list --json --plugin ") + WIPER_ADAPTER_PLUGIN);
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto list = nlohmann::json::parse(json.out);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0]["name"], "adapter-sinusoid");
  EXPECT_EQ(list[0]["abi_version"], 2);
  EXPECT_EQ(list[0]["plants"], nlohmann::json({"square-wedge", "wiper"}));
  ASSERT_EQ(list[0]["parameters"].size(), 5u);
  EXPECT_EQ(list[0]["parameters"][0]["name"], "amplitude");
  EXPECT_EQ(list[0]["parameters"][0]["max"], 1.0);
  const CommandResult malformed = run_wiper(std::string("control list --plugin ") + WIPER_MALFORMED_PLUGIN_3);
  EXPECT_EQ(malformed.exit_code, 2);
  EXPECT_NE(malformed.err.find("parameter 1 (offset): min 1 > max 0.5"), std::string::npos) << malformed.err;
}

TEST(PluginAbi2Cli, APluginIsFoundByNameInWiperPluginPath) {
  const fs::path dir = fresh_directory("abi2-name");
  const fs::path plugins = dir / "plugins";
  fs::create_directories(plugins);
  fs::copy_file(WIPER_ADAPTER_PLUGIN, plugins / "libsine.so");
  const fs::path file = write_scenario(dir, kWiperPlant, "  plugin: sine\n  parameters: {amplitude: 0.02}\n");
  const std::string run = "run " + file.string() + " --out " + (dir / "out").string();
  // The program inherits this process's environment.
  ::setenv("WIPER_PLUGIN_PATH", ("/nonexistent:" + plugins.string()).c_str(), 1);
  const CommandResult found = run_wiper(run);
  EXPECT_EQ(found.exit_code, 0) << found.out << found.err;
  const std::string resolved = read_text(dir / "out" / "scenario.yaml");
  EXPECT_NE(resolved.find((plugins / "libsine.so").string()), std::string::npos) << resolved;
  ::setenv("WIPER_PLUGIN_PATH", "/nonexistent", 1);
  const CommandResult missing = run_wiper(run);
  ::unsetenv("WIPER_PLUGIN_PATH");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find(file.string() + ":4:11: controller.plugin: "), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("looked for /nonexistent/sine.so, /nonexistent/libsine.so"), std::string::npos)
      << missing.err;
  fs::remove_all(dir);
}

// The same refusal, at the same place, as sinusoidal's amplitude out of range.
TEST(PluginAbi2Cli, ParametersAreRefusedAsABuiltInsAtTheirLine) {
  const fs::path dir = fresh_directory("abi2-parameters");
  const std::string plugin = std::string("  plugin: ") + WIPER_ADAPTER_PLUGIN + "\n";
  const fs::path out_of_range = write_scenario(dir, kWiperPlant, plugin + "  parameters:\n    amplitude: 5\n");
  const CommandResult refused = run_wiper("run " + out_of_range.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find(out_of_range.string() +
                             ":6:16: controller.parameters.amplitude: 5 is out of range; expected a number in [0, 1] rad"),
            std::string::npos)
      << refused.err;
  const fs::path misspelt = write_scenario(dir, kWiperPlant, plugin + "  parameters:\n    amplitud: 0.1\n");
  const CommandResult unknown = run_wiper("run " + misspelt.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find(misspelt.string() + ":6:5: controller.parameters.amplitud: "), std::string::npos)
      << unknown.err;
  EXPECT_NE(unknown.err.find("amplitude"), std::string::npos) << unknown.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(PluginAbi2Cli, APluginForOtherPlantsIsRefusedBeforeTheRun) {
  const fs::path dir = fresh_directory("abi2-plant");
  const fs::path file = write_scenario(dir, "{kind: ball, backend: exact}",
                                       std::string("  plugin: ") + WIPER_ADAPTER_PLUGIN + "\n",
                                       "{throw: {position_m: 0.3, velocity_mps: 0}}");
  const CommandResult refused = run_wiper("run " + file.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(refused.exit_code, 2) << refused.out;
  EXPECT_NE(refused.err.find(file.string() + ":4:11: controller.plugin: adapter-sinusoid does not apply to the ball plant"),
            std::string::npos)
      << refused.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(PluginAbi2Cli, AnExceptionInOnImpactIsAControllerFaultWithItsMessage) {
  const fs::path dir = fresh_directory("abi2-throw");
  const fs::path file = write_scenario(dir, kWiperPlant,
                                       std::string("  plugin: ") + WIPER_ADAPTER_PLUGIN +
                                           "\n  parameters: {amplitude: 0, fault: 3}\n");
  const CommandResult run = run_wiper("run " + file.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  EXPECT_NE(run.out.find("failed in on_impact: adapter plugin: thrown in on_impact at t = "), std::string::npos)
      << run.out;
  const auto summary = nlohmann::json::parse(read_text(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["loop_outcome"], "controller-fault");
  EXPECT_TRUE(fs::exists(dir / "out" / "impacts.csv"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wiper::test

// The registry runs a plugin where its spec says (controllers/plugin_launch.h):
// by default in the plugin host, where a crash or a block is an exception from
// the call, with the spec's per-call timeout; in process when asked, where the
// same crash ends the program.
#include "controllers/plugin_launch.h"

#include <sys/wait.h>
#include <gtest/gtest.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "controllers/registry.h"
#include "core/parameter_error.h"

namespace wiper::controllers {
namespace {

PlantConstants wiper_constants() {
  PlantConstants constants;
  constants.kind = PlantKind::kWiper;
  constants.arm_count = 2;
  return constants;
}

ControllerSpec faulty(const std::string& fault) {
  ControllerSpec spec;
  spec.plugin_path = WIPER_FAULTY_PLUGIN;
  spec.parameters = {{"fault", fault}, {"during", "tick"}, {"at", "3"}};
  return spec;
}

// The message of what the third tick threw, or "" if it returned.
std::string third_tick_fault(Controller& controller) {
  controller.reset(wiper_constants(), 0.0);
  ArmMeasurement arms;
  arms.arm_count = 2;
  try {
    for (int tick = 0; tick < 3; ++tick) {
      arms.t_s = 1e-3 * tick;
      controller.on_tick(arms);
    }
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

bool no_child_left() { return ::waitpid(-1, nullptr, WNOHANG) == -1 && errno == ECHILD; }

TEST(PluginLaunch, IsolationsAreNamedAsInScenarioFiles) {
  EXPECT_STREQ(to_string(PluginIsolation::kProcess), "process");
  EXPECT_STREQ(to_string(PluginIsolation::kInProcess), "in-process");
  EXPECT_EQ(ControllerSpec{}.plugin_launch.isolation, PluginIsolation::kProcess);
}

TEST(PluginLaunch, ByDefaultTheRegistryRunsAPluginInItsOwnProcess) {
  const ControllerRegistry registry;
  {
    const auto controller = registry.create(faulty("crash"), PlantKind::kWiper);
    const std::string fault = third_tick_fault(*controller);
    EXPECT_NE(fault.find("died in on_tick: its process "), std::string::npos) << fault;
    // Under AddressSanitizer the child reports the SEGV and aborts instead.
    EXPECT_TRUE(fault.find("killed by signal 11 (Segmentation fault)") != std::string::npos ||
                fault.find("killed by signal 6") != std::string::npos ||
                fault.find("exited with status") != std::string::npos)
        << fault;
  }
  EXPECT_TRUE(no_child_left());
}

TEST(PluginLaunch, TheCallTimeoutIsTheSpecs) {
  ControllerSpec spec = faulty("block");
  spec.plugin_launch.host.call_timeout_s = 0.2;
  const auto start = std::chrono::steady_clock::now();
  {
    const auto controller = ControllerRegistry().create(spec, PlantKind::kWiper);
    const std::string fault = third_tick_fault(*controller);
    EXPECT_NE(fault.find("did not answer on_tick within 0.2 s: its process was killed"), std::string::npos) << fault;
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 3.0);
  EXPECT_TRUE(no_child_left());
  spec.plugin_launch.host.call_timeout_s = 0;
  EXPECT_THROW(ControllerRegistry().create(spec, PlantKind::kWiper), ParameterError);
}

TEST(PluginLaunch, BothIsolationsGiveTheSameCommandsToTheBit) {
  ControllerSpec spec;
  spec.plugin_path = WIPER_EXAMPLE_PLUGIN;
  spec.parameters = {{"amplitude", "0.15"}, {"omega_radps", "3.4"}};
  const auto isolated = ControllerRegistry().create(spec, PlantKind::kWiper);
  spec.plugin_launch.isolation = PluginIsolation::kInProcess;
  const auto here = ControllerRegistry().create(spec, PlantKind::kWiper);
  for (Controller* controller : {isolated.get(), here.get()}) controller->reset(wiper_constants(), 0.0);
  ArmMeasurement arms;
  arms.arm_count = 2;
  for (int tick = 0; tick < 2000; tick += 7) {
    arms.t_s = 1e-3 * tick;
    if (tick % 300 == 0) {
      isolated->on_impact({arms.t_s, 0});
      here->on_impact({arms.t_s, 0});
    }
    const ArmCommand a = isolated->on_tick(arms), b = here->on_tick(arms);
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(a.arms[i].position, b.arms[i].position) << tick;
      EXPECT_EQ(a.arms[i].velocity, b.arms[i].velocity) << tick;
      EXPECT_EQ(a.arms[i].acceleration, b.arms[i].acceleration) << tick;
    }
  }
}

TEST(PluginLaunch, LoadRefusalsAreTheSameEitherWay) {
  ControllerSpec spec;
  spec.plugin_path = WIPER_EXAMPLE_PLUGIN;
  spec.parameters = {{"amplitude", "5"}};
  std::string messages[2];
  for (const PluginIsolation isolation : {PluginIsolation::kProcess, PluginIsolation::kInProcess}) {
    spec.plugin_launch.isolation = isolation;
    try {
      ControllerRegistry().create(spec, PlantKind::kWiper);
      ADD_FAILURE() << "accepted with isolation " << to_string(isolation);
    } catch (const ParameterError& error) {
      messages[static_cast<int>(isolation)] = error.what();
    }
  }
  EXPECT_NE(messages[0].find("invalid amplitude = 5"), std::string::npos) << messages[0];
  EXPECT_EQ(messages[0], messages[1]);
}

// What kInProcess trades for its speed: the plugin's crash is the program's.
TEST(PluginLaunchDeathTest, InProcessACrashEndsTheProgram) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  ControllerSpec spec = faulty("crash");
  spec.plugin_launch.isolation = PluginIsolation::kInProcess;
  EXPECT_DEATH(
      {
        const auto controller = ControllerRegistry().create(spec, PlantKind::kWiper);
        third_tick_fault(*controller);
      },
      "");
}

}  // namespace
}  // namespace wiper::controllers

#include "controllers/plugin_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "controllers/registry.h"
#include "core/parameter_error.h"

namespace wiper::controllers {
namespace {

PlantConstants ball_constants() {
  PlantConstants constants;
  constants.kind = PlantKind::kBall;
  constants.arm_count = 1;
  return constants;
}

TEST(PluginController, TheExamplePluginLoadsAndDrivesTheArms) {
  ControllerRegistry registry;
  ControllerSpec spec;
  spec.plugin_path = WIPER_EXAMPLE_PLUGIN;
  spec.parameters = {{"amplitude", "0.02"}, {"omega_radps", "10"}};
  auto controller = registry.create(spec, PlantKind::kBall);
  controller->reset(ball_constants(), 0.0);
  controller->on_impact({0.1, 0});
  ArmMeasurement arms;
  arms.t_s = 0.3;
  arms.arm_count = 1;
  const ArmCommand command = controller->on_tick(arms);
  EXPECT_NEAR(command.arms[0].position, 0.02 * std::sin(3.0), 1e-15);
  EXPECT_NEAR(command.arms[0].velocity, 0.2 * std::cos(3.0), 1e-15);
  EXPECT_NEAR(command.arms[0].acceleration, -2.0 * std::sin(3.0), 1e-14);
}

void expect_refusal(const std::string& path, const std::map<std::string, std::string>& parameters,
                    const std::string& fragment) {
  try {
    load_plugin_controller(path, parameters, PlantKind::kWiper);
    FAIL() << "accepted " << path;
  } catch (const ParameterError& error) {
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
  }
}

TEST(PluginController, RefusesWhatCannotBeUsed) {
  expect_refusal(WIPER_WRONG_VERSION_PLUGIN, {}, "built for ABI version 3");
  expect_refusal(WIPER_NO_ENTRY_PLUGIN, {}, "does not export wiper_controller_plugin_entry");
  expect_refusal("/nonexistent/libcontroller.so", {}, "cannot load it");
  expect_refusal(WIPER_EXAMPLE_PLUGIN, {{"amplitude", "5"}}, "invalid amplitude = 5");
  expect_refusal(WIPER_EXAMPLE_PLUGIN, {{"amplitud", "0.1"}}, "unknown parameter amplitud");
}

}  // namespace
}  // namespace wiper::controllers

// Valid scenarios: what they load to, that the resolved YAML loads back to the
// same Scenario, the runnability check, and the conversions at the boundary.
#include "scenario/loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/units.h"
#include "scenario/writer.h"

namespace wiper::scenario {
namespace {

namespace fs = std::filesystem;

const fs::path kDir = WIPER_SCENARIO_TEST_DIR;

Scenario load(const std::string& relative, std::vector<std::string> overrides = {}) {
  return load_scenario(kDir / relative, LoadOptions{std::move(overrides), false});
}

// Writes the resolved YAML to a fresh file and loads it again.
Scenario reload(const Scenario& scenario, const std::string& name) {
  const fs::path file = fs::temp_directory_path() / ("wiper-scenario-" + name + ".yaml");
  std::ofstream(file) << to_yaml(scenario);
  const Scenario again = load_scenario(file);
  fs::remove(file);
  return again;
}

std::string refusal(const std::string& relative, const LoadOptions& options) {
  try {
    load_scenario(kDir / relative, options);
  } catch (const ScenarioError& error) {
    return error.what();
  }
  return "accepted";
}

TEST(ScenarioLoader, WiperPeriodOneHasItsValuesInSiAndRadians) {
  const Scenario s = load("valid/wiper_period_one.yaml");
  EXPECT_EQ(s.name, "wiper-period-one");
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.sensor.seed(), 7u);
  EXPECT_EQ(s.plant.kind, PlantKind::kWiper);
  EXPECT_EQ(s.plant.backend, Backend::kMap);
  EXPECT_EQ(s.plant.theta_rad, deg_to_rad(40.0));
  EXPECT_EQ(s.plant.g_mps2, table_gravity(deg_to_rad(15.0)));
  EXPECT_EQ(s.plant.arm_max, deg_to_rad(30.0));
  EXPECT_EQ(s.plant.arm_length_m, 1.2);   // the map plant's long arms
  EXPECT_EQ(s.plant.puck_radius_m, 0.0);  // the maps' point puck
  EXPECT_EQ(s.controller.name, "sinusoidal");
  EXPECT_EQ(s.controller.parameters.at("amplitude_deg"), "9");
  EXPECT_EQ(s.controller.parameters.count("phase_rad"), 1u);  // a default, filled in
  // The estimates default to the true constants.
  EXPECT_EQ(s.controller.restitution_estimate, 0.7);
  EXPECT_EQ(s.controller.g_estimate_mps2, s.plant.g_mps2);
  EXPECT_EQ(s.controller.theta_estimate_rad, s.plant.theta_rad);
  EXPECT_EQ(s.initial.kind, InitialKind::kOrbit);
  EXPECT_EQ(s.initial.perturbation, 0.01);
  EXPECT_EQ(s.stop.impacts, 200);
  EXPECT_FALSE(s.stop.duration_s);
  EXPECT_EQ(s.output.directory, "out/wiper-period-one");
  EXPECT_EQ(s.output.write,
            (std::vector<OutputItem>{OutputItem::kImpacts, OutputItem::kSummary, OutputItem::kFigures}));
  EXPECT_TRUE(s.reference.empty());
}

TEST(ScenarioLoader, EstimatesReferencesAndSensorsAreTyped) {
  const Scenario mirror = load("valid/wiper_mirror_figure_7_1.yaml");
  EXPECT_EQ(mirror.controller.restitution_estimate, 0.65);
  EXPECT_EQ(mirror.plant.restitution, 0.7);
  EXPECT_EQ(controller_constants(mirror).restitution, 0.65);
  ASSERT_EQ(mirror.reference.segments().size(), 3u);
  EXPECT_EQ(mirror.reference.segments()[1].from_impact, 50);
  EXPECT_EQ(mirror.sensor.contact.latency_s, 0.002);
  EXPECT_EQ(mirror.initial.position_m, (std::vector<double>{0.05, 0.8}));
  EXPECT_EQ(mirror.name, "wiper_mirror_figure_7_1");  // the file's stem

  const Scenario ball = load("valid/ball_deadbeat.yaml");
  EXPECT_EQ(ball.plant.g_mps2, 9.81);
  EXPECT_EQ(ball.controller.parameters.at("gamma_mps2"), "gamma_stat");
  EXPECT_EQ(ball.controller.tick_s, 0.0005);
  ASSERT_EQ(ball.reference.segments().size(), 2u);
  EXPECT_EQ(ball.reference.segments()[1].velocity_ref, 3.0);
  EXPECT_EQ(ball.initial.position_m, (std::vector<double>{0.3}));
  EXPECT_EQ(controller_constants(ball).arm_count, 1);

  const Scenario square = load("valid/square_wedge_phase.yaml");
  EXPECT_EQ(square.plant.theta_rad, kPi / 4);
  EXPECT_EQ(square.plant.arm_min, -0.5);
  EXPECT_EQ(square.output.frame_rate_hz, 60.0);
}

TEST(ScenarioLoader, EveryValidScenarioRoundTripsThroughItsResolvedYaml) {
  for (const char* file : {"valid/wiper_period_one.yaml", "valid/wiper_mirror_figure_7_1.yaml",
                           "valid/ball_deadbeat.yaml", "valid/square_wedge_phase.yaml",
                           "valid/wiper_physics.yaml", "valid/wiper_accelerometer.yaml", "include/child.yaml",
                           "include/nested/grandchild.yaml"}) {
    SCOPED_TRACE(file);
    const Scenario first = load(file);
    const Scenario second = reload(first, "round-trip");
    EXPECT_TRUE(first == second);
    EXPECT_EQ(to_yaml(first), to_yaml(second));
  }
}

TEST(ScenarioLoader, TheAccelerometerHasItsOwnKeysAndSeed) {
  const Scenario s = load("valid/wiper_accelerometer.yaml");
  EXPECT_EQ(s.sensor.kind, SensorKind::kAccelerometer);
  EXPECT_EQ(s.sensor.accelerometer.threshold_radps2, 0.4);
  EXPECT_EQ(s.sensor.accelerometer.noise_radps2, 0.05);
  EXPECT_EQ(s.sensor.accelerometer.latency_s, 0.001);
  EXPECT_EQ(s.sensor.accelerometer.miss_probability, 0.02);
  EXPECT_EQ(s.sensor.accelerometer.refractory_s, 0.1);  // the default
  EXPECT_EQ(s.sensor.seed(), 11u);
  EXPECT_EQ(s.seed, 3u);
  // The contact sensor's seed is the scenario's unless given.
  const Scenario contact = load("valid/wiper_physics.yaml", {"seed=5"});
  EXPECT_EQ(contact.sensor.kind, SensorKind::kContact);
  EXPECT_EQ(contact.sensor.seed(), 5u);
  EXPECT_NE(to_yaml(s).find("kind: accelerometer"), std::string::npos);
}

TEST(ScenarioLoader, RoundTripKeepsOddAnglesAndOverriddenValuesBitForBit) {
  const Scenario odd = load("valid/wiper_period_one.yaml",
                            {"plant.theta_deg=37.3", "plant.incline_deg=14.9", "plant.arm_min_deg=-0.1",
                             "controller.theta_estimate_deg=41.7", "initial.orbit.perturbation=-0.003"});
  EXPECT_TRUE(odd == reload(odd, "odd"));
  for (double degrees = -89.9; degrees < 90.0; degrees += 0.37) {
    const double radians = deg_to_rad(degrees);
    EXPECT_EQ(deg_to_rad(std::stod(degrees_text(radians))), radians) << degrees;
  }
  EXPECT_EQ(degrees_text(deg_to_rad(40.0)), "40");
  EXPECT_EQ(degrees_text(deg_to_rad(15.0)), "15");
}

TEST(ScenarioLoader, PhysicsRunsForEveryPlant) {
  const Scenario physics = load("valid/wiper_physics.yaml");
  EXPECT_EQ(physics.plant.backend, Backend::kPhysics);
  EXPECT_EQ(physics.motors.servo_gain_per_s, 150.0);
  EXPECT_EQ(physics.motors.speed_limit_radps, 20.0);  // physics_model.h's default
  EXPECT_EQ(physics.plant.arm_length_m, 0.8);
  EXPECT_EQ(physics.controller.theta_estimate_rad, deg_to_rad(41.0));
  // Its video output is drawn from the recording by the renderer.
  EXPECT_EQ(refusal("valid/wiper_physics.yaml", {{}, true}), "accepted");
  EXPECT_EQ(refusal("valid/wiper_physics.yaml", {{"output.write=[impacts, summary]"}, true}), "accepted");
  EXPECT_EQ(refusal("valid/wiper_period_one.yaml", {{}, true}), "accepted");
  EXPECT_EQ(refusal("valid/ball_deadbeat.yaml", {{"plant.backend=physics"}, true}), "accepted");
  const std::string planar_ball = refusal("valid/ball_deadbeat.yaml", {{"plant.backend=exact-planar"}, true});
  EXPECT_NE(planar_ball.find("plant.backend: 'exact-planar' does not apply to the ball plant"), std::string::npos)
      << planar_ball;
}

TEST(ScenarioLoader, PluginPathsAreResolvedAndLoadedOnlyWhenRunnabilityIsChecked) {
  // Any existing file passes the load; only loading it tells a plugin from a text file.
  const std::vector<std::string> plugin = {"controller.name=", "controller.plugin=" + (kDir / "CMakeLists.txt").string(),
                                           "controller.parameters={gain: 2}"};
  const Scenario s = load("valid/wiper_period_one.yaml", plugin);
  EXPECT_EQ(s.controller.plugin_path, (kDir / "CMakeLists.txt").string());
  EXPECT_EQ(s.controller.parameters.at("gain"), "2");
  EXPECT_EQ(s.controller.parameters.at("amplitude_deg"), "9");  // merged with the file's
  const std::string message = refusal("valid/wiper_period_one.yaml", {plugin, true});
  EXPECT_NE(message.find("--set controller.plugin="), std::string::npos) << message;
  EXPECT_NE(message.find(": controller.plugin: "), std::string::npos) << message;
}

TEST(ScenarioLoader, ControllerCreationRefusalsComeAtLoadAtTheParameter) {
  const std::string message = refusal(
      "valid/wiper_mirror_figure_7_1.yaml",
      {{"controller.name=wiper_feedback", "controller.parameters={pattern_feedforward: 0.5}"}, false});
  EXPECT_NE(message.find("controller.parameters.pattern_feedforward: "), std::string::npos) << message;
}

TEST(ScenarioLoader, RefusalsAreParameterErrorsWithTheirParts) {
  try {
    load("valid/wiper_period_one.yaml", {"plant.restitutoin=0.5"});
    FAIL();
  } catch (const ParameterError& error) {  // what the CLI already catches
    const auto& located = dynamic_cast<const ScenarioError&>(error);
    EXPECT_EQ(located.where().file, "--set plant.restitutoin=0.5");
    EXPECT_EQ(located.where().line, 0);
    EXPECT_EQ(located.key_path(), "plant.restitutoin");
    EXPECT_EQ(located.problem(), "unknown key");
    EXPECT_EQ(located.suggestion(), "restitution");
  }
}

TEST(ScenarioLoader, AMissingFileIsRefusedWithItsName) {
  EXPECT_EQ(refusal("valid/none.yaml", {}),
            (kDir / "valid/none.yaml").string() +
                ": cannot read the file; expected an existing, readable scenario file");
}

}  // namespace
}  // namespace wiper::scenario

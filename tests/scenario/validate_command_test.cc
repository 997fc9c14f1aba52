// `wiper validate`, on a CLI11 app of its own: the verdict per file, the exit
// code, --set, --runnable and --json.
#include "cli/validate_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace wiper::cli {
namespace {

const std::string kDir = WIPER_SCENARIO_TEST_DIR;

struct Outcome {
  int exit_code = -1;
  std::string out;
};

Outcome validate(std::vector<std::string> arguments) {
  CLI::App app{"test"};
  std::function<int()> action;
  register_validate_command(app, action);
  arguments.insert(arguments.begin(), "validate");
  std::reverse(arguments.begin(), arguments.end());  // CLI11 takes them last first
  app.parse(arguments);
  std::stringstream captured;
  std::streambuf* saved = std::cout.rdbuf(captured.rdbuf());
  Outcome outcome;
  outcome.exit_code = action();
  std::cout.rdbuf(saved);
  outcome.out = captured.str();
  return outcome;
}

TEST(ValidateCommand, ValidFilesAreOkAndExitZero) {
  const std::string a = kDir + "/valid/wiper_period_one.yaml", b = kDir + "/include/child.yaml";
  const Outcome outcome = validate({a, b});
  EXPECT_EQ(outcome.exit_code, 0);
  EXPECT_EQ(outcome.out, a + ": ok\n" + b + ": ok\n");
}

TEST(ValidateCommand, AnInvalidFileGivesItsErrorAndExitTwo) {
  const std::string good = kDir + "/valid/ball_deadbeat.yaml";
  const std::string bad = kDir + "/malformed/restitution_above_one.yaml";
  const Outcome outcome = validate({good, bad});
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_EQ(outcome.out, good + ": ok\n" + bad +
                             ":3:16: plant.restitution: 1.2 is out of range; expected a number in [0, 1]\n");
}

TEST(ValidateCommand, SetAndRunnableApplyToEveryFile) {
  const std::string file = kDir + "/valid/wiper_physics.yaml";
  EXPECT_EQ(validate({file}).exit_code, 0);
  EXPECT_EQ(validate({"--runnable", file}).exit_code, 0);
  // Valid, but a text file is no plugin: only --runnable loads it.
  const std::vector<std::string> not_a_plugin = {"--set", "controller.name=", "--set",
                                                 "controller.plugin=" + kDir + "/CMakeLists.txt"};
  std::vector<std::string> plain = not_a_plugin, runnable = not_a_plugin;
  plain.push_back(file);
  runnable.insert(runnable.begin(), "--runnable");
  runnable.push_back(file);
  EXPECT_EQ(validate(plain).exit_code, 0);
  const Outcome refused = validate(runnable);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.out.find("plugin"), std::string::npos) << refused.out;
  EXPECT_EQ(validate({"--runnable", "--set", "plant.backend=map", "--set", "output.write=[impacts]", file})
                .exit_code,
            0);
  const Outcome misspelt = validate({"--set", "plant.restitutoin=0.5", file});
  EXPECT_EQ(misspelt.out,
            "--set plant.restitutoin=0.5: plant.restitutoin: unknown key; expected one of: kind, backend, "
            "theta_deg, incline_deg, gravity_mps2, restitution, friction, pivot_separation_m, "
            "arm_length_m, puck_radius_m, puck_mass_kg, physics_mode, arm_mass_kg, puck_thickness_m, "
            "arm_min_deg, arm_max_deg, arm_min_m, arm_max_m; did you mean restitution?\n");
}

TEST(ValidateCommand, JsonNamesEveryPartOfTheError) {
  const std::string good = kDir + "/valid/wiper_period_one.yaml";
  const std::string bad = kDir + "/malformed/unknown_controller.yaml";
  const Outcome outcome = validate({"--json", good, bad});
  EXPECT_EQ(outcome.exit_code, 2);
  const nlohmann::json json = nlohmann::json::parse(outcome.out);
  EXPECT_FALSE(json["valid"].get<bool>());
  ASSERT_EQ(json["files"].size(), 2u);
  EXPECT_TRUE(json["files"][0]["ok"].get<bool>());
  const nlohmann::json& error = json["files"][1]["error"];
  EXPECT_EQ(error["source"], bad);
  EXPECT_EQ(error["line"], 3);
  EXPECT_EQ(error["column"], 9);
  EXPECT_EQ(error["key"], "controller.name");
  EXPECT_EQ(error["suggestion"], "sinusoidal");
  EXPECT_EQ(error["problem"], "unknown controller 'sinusiodal'");
}

TEST(ValidateCommand, AFileIsRequired) {
  CLI::App app{"test"};
  std::function<int()> action;
  register_validate_command(app, action);
  EXPECT_THROW(app.parse(std::vector<std::string>{"validate"}), CLI::RequiredError);
}

}  // namespace
}  // namespace wiper::cli

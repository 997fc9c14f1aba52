// controller.python and controller.class: read relative to the scenario file
// and made absolute, refused with their location where they do not apply or
// hold no valid value, and written back into the resolved scenario so that it
// loads to the same Scenario. (Loading reads no Python: only check_runnable
// starts the interpreter, tests/cli/run_python_test.cc.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "controllers/plugin_host.h"
#include "scenario/loader.h"
#include "scenario/writer.h"

namespace wiper::scenario {
namespace {

namespace fs = std::filesystem;

// A folder with law.py and a scenario whose controller section is
// `controller` (indented by two spaces, from line 3).
struct Folder {
  fs::path dir = fs::temp_directory_path() / ("wiper-python-scenario-" + std::to_string(::getpid()));
  Folder() {
    fs::create_directories(dir / "laws");
    std::ofstream(dir / "laws" / "law.py") << "# not read by the loader\n";
  }
  ~Folder() { fs::remove_all(dir); }
  fs::path scenario(const std::string& controller) const {
    const fs::path file = dir / "run.yaml";
    std::ofstream(file) << "plant: {kind: wiper, backend: exact-planar, theta_deg: 40}\n"
                        << "controller:\n"
                        << controller << "initial: {throw: {position_m: [0.05, 0.45]}}\n"
                        << "stop: {duration_s: 1}\n";
    return file;
  }
  std::string refusal(const std::string& controller) const {
    const fs::path file = scenario(controller);
    try {
      load_scenario(file);
    } catch (const ScenarioError& error) {
      std::string message = error.what();
      if (message.rfind(file.string(), 0) == 0) message.replace(0, file.string().size(), "FILE");
      return message;
    }
    return "accepted";
  }
};

TEST(PythonControllerScenario, TheFileIsRelativeToTheScenarioAndMadeAbsolute) {
  const Folder folder;
  const Scenario s = load_scenario(folder.scenario("  python: laws/law.py\n  parameters: {gain: 2}\n"));
  EXPECT_EQ(s.controller.python_path, (folder.dir / "laws" / "law.py").string());
  EXPECT_EQ(s.controller.python_class, "");
  EXPECT_EQ(s.controller.parameters.at("gain"), "2");
  EXPECT_EQ(s.controller.call_timeout_s, controllers::PluginHostOptions{}.call_timeout_s);
  const controllers::ControllerSpec spec = controller_spec(s);
  EXPECT_EQ(spec.python_path, s.controller.python_path);
  EXPECT_TRUE(spec.plugin_path.empty());
  EXPECT_TRUE(spec.name.empty());
}

TEST(PythonControllerScenario, TheClassAndTheTimeoutAreReadAndWrittenBack) {
  const Folder folder;
  const Scenario s =
      load_scenario(folder.scenario("  python: laws/law.py\n  class: Mirror\n  call_timeout_s: 0.5\n"));
  EXPECT_EQ(s.controller.python_class, "Mirror");
  EXPECT_EQ(controller_spec(s).python_class, "Mirror");
  EXPECT_EQ(controller_spec(s).plugin_launch.host.call_timeout_s, 0.5);
  const fs::path resolved = folder.dir / "resolved.yaml";
  std::ofstream(resolved) << to_yaml(s);
  const Scenario again = load_scenario(resolved);
  EXPECT_TRUE(again == s);
  EXPECT_EQ(again.controller.python_path, s.controller.python_path);
}

TEST(PythonControllerScenario, WhatDoesNotApplyIsRefusedAtItsKey) {
  const Folder folder;
  EXPECT_EQ(folder.refusal("  python: laws/nothing.py\n"),
            "FILE:3:11: controller.python: no such file 'laws/nothing.py' (looked for " +
                (folder.dir / "laws" / "nothing.py").string() +
                "); expected a Python controller, relative to the scenario file that names it");
  EXPECT_EQ(folder.refusal("  python: laws/law.py\n  isolation: in-process\n"),
            "FILE:4:14: controller.isolation: a Python controller cannot run in-process; expected isolation: "
            "process (a Python controller always runs in a python3 process of its own)");
  EXPECT_EQ(folder.refusal("  name: sinusoidal\n  class: Mirror\n"),
            "FILE:4:3: controller.class: applies only to controller.python; expected controller.python, or no "
            "class (the class of a Python controller's file)");
  EXPECT_EQ(folder.refusal("  python: laws/law.py\n  name: sinusoidal\n"),
            "FILE:3:11: controller.python: given with controller.name; expected either a Python controller or "
            "controller.name, not both");
  EXPECT_EQ(folder.refusal("  python: laws/law.py\n  class: 2nd-law\n"),
            "FILE:4:10: controller.class: got '2nd-law'; expected the name of a class in laws/law.py");
  EXPECT_EQ(folder.refusal("  python: laws/law.py\n  call_timeout_s: 0\n"),
            "FILE:4:19: controller.call_timeout_s: 0 is out of range; expected a number in (0, 3600] s");
}

}  // namespace
}  // namespace wiper::scenario

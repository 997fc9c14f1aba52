// controller.python: a Python controller (controllers/python_controller.h),
// its file, the class in it, and where it runs. Its parameters are read as a
// plugin's (read_controller.cc) and validated against the class's declared
// table when it is loaded (loader.cc), with a built-in's messages.
#include <algorithm>
#include <cctype>
#include <filesystem>

#include "scenario/sections.h"

namespace wiper::scenario {

namespace fs = std::filesystem;

void read_python_source(const MapReader& controller, ControllerSetup& setup) {
  const Node& python = *controller.get("python");
  const std::string path = controller.key_path("python");
  if (python.kind != Node::Kind::kScalar || python.scalar.empty())
    throw ScenarioError(python.where, path, std::string("got ") + describe(python.kind),
                        "the path of a Python file holding a controller class");
  // Relative to the file that names it (a --set: the working directory), made
  // absolute so that the resolved scenario finds it from anywhere.
  fs::path file(python.scalar);
  if (file.is_relative() && python.where.line > 0) file = fs::path(python.where.file).parent_path() / file;
  file = fs::absolute(file).lexically_normal();
  std::error_code error;
  if (!fs::is_regular_file(file, error))
    throw ScenarioError(python.where, path,
                        "no such file '" + python.scalar + "' (looked for " + file.string() + ")",
                        "a Python controller, relative to the scenario file that names it");
  setup.python_path = file.string();
  setup.python_class = controller.text("class", "");
  const std::string& name = setup.python_class;
  const auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  if (controller.get("class") &&
      (name.empty() || std::isdigit(static_cast<unsigned char>(name[0])) || !std::all_of(name.begin(), name.end(), word)))
    controller.fail("class", "got '" + name + "'", "the name of a class in " + python.scalar);
}

void read_python_isolation(const MapReader& controller, ControllerSetup& setup) {
  using controllers::PluginIsolation;
  const std::string process = to_string(PluginIsolation::kProcess);
  const std::string in_process = to_string(PluginIsolation::kInProcess);
  if (controller.choice("isolation", {process, in_process}, process) == in_process)
    controller.fail("isolation", "a Python controller cannot run in-process",
                    "isolation: process (a Python controller always runs in a python3 process of its own)");
  setup.isolation = PluginIsolation::kProcess;
  // The plugin host's own bounds (PluginHostOptions::validate).
  setup.call_timeout_s = controller.number("call_timeout_s", {0, 3600, Bound::kOpen, Bound::kClosed, "s"},
                                           setup.call_timeout_s);
}

}  // namespace wiper::scenario

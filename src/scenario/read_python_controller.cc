// controller.python: a Python controller (controllers/python_controller.h),
// its file, the class in it, and where it runs. Its parameters are read as a
// plugin's (read_controller.cc) and validated against the class's declared
// table when it is loaded (loader.cc), with a built-in's messages.
#include <algorithm>
#include <cctype>
#include <filesystem>

#include "controllers/plugin_description.h"
#include "controllers/python_controller.h"
#include "core/parameter_error.h"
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

namespace {

const Node* child(const Node* node, const std::string& key) {
  const MapEntry* entry = node && node->kind == Node::Kind::kMap ? node->entry(key) : nullptr;
  return entry ? &entry->value : nullptr;
}

// A refusal of the file itself ("controller.python" = the file, allowed "a
// controller that loads...", reason) reads best as its reason alone, which
// names the file and the line; any other (a plant, a parameter) as it is.
std::string problem_of(const ParameterError& error) {
  const std::string message = error.what();
  if (error.name() != "controller.python") return message;
  const std::string plain = ParameterError(error.name(), error.value(), error.allowed()).what();
  if (message.size() > plain.size() + 3 && message.compare(0, plain.size() + 2, plain + " (") == 0 &&
      message.back() == ')')
    return message.substr(plain.size() + 2, message.size() - plain.size() - 3);
  return message;
}

}  // namespace

void check_python_controller(const Node& tree, const Scenario& scenario) {
  const Node* section = child(&tree, "controller");
  const Node* python = child(section, "python");
  const SourceLocation& where = python ? python->where : tree.where;
  const controllers::ControllerSpec spec = controller_spec(scenario);
  const auto refused = [&](const ParameterError& error) {
    return ScenarioError(where, "controller.python", problem_of(error),
                         "a Python controller that loads (docs/python-controllers.md)");
  };
  controllers::PluginDescription description;
  try {
    description = controllers::describe_python_controller(spec.python_path, spec.python_class,
                                                          spec.plugin_launch.host);
    controllers::require_plugin_plant(description, scenario.plant.kind);
  } catch (const ParameterError& error) {
    throw refused(error);
  }
  // The given parameters against the declared table, with a built-in's
  // messages at each value (read_controller.cc).
  std::vector<std::string> names;
  for (const controllers::ParameterSpec& declared : description.parameters) names.push_back(declared.name);
  const Node* given = child(section, "parameters");
  const MapReader parameters(given, "controller.parameters", names, section ? section->where : tree.where,
                             "parameters of " + description.name + " (" + spec.python_path + ")");
  if (given && given->kind == Node::Kind::kMap)
    for (const MapEntry& entry : given->entries) {
      if (entry.value.is_null()) continue;
      for (const controllers::ParameterSpec& declared : description.parameters)
        if (declared.name == entry.key) check_parameter(declared, entry.value, parameters.key_path(entry.key));
    }
  // Created once, as the run will: a refusal of __init__ comes now.
  try {
    controllers::load_python_controller(spec.python_path, spec.python_class, spec.parameters,
                                        spec.plugin_launch.host, scenario.plant.kind);
  } catch (const ParameterError& error) {
    throw refused(error);
  }
}

}  // namespace wiper::scenario

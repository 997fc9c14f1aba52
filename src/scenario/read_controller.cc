// The controller section: a built-in checked against the registry (name,
// plant, every parameter and its range), a plugin (its file must exist; its
// parameters are the plugin's to check, when it is loaded; where it runs) or a
// Python controller (read_python_controller.cc), and the constants the
// controller is told, which default to the plant's true ones.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

#include "controllers/plugin_search.h"
#include "core/units.h"
#include "scenario/sections.h"

namespace wiper::scenario {

namespace {

namespace fs = std::filesystem;
using controllers::ControllerInfo;
using controllers::ParameterSpec;

constexpr Bound kOpen = Bound::kOpen, kClosed = Bound::kClosed;

const ControllerInfo& read_builtin(const MapReader& controller, const PlantSpec& plant,
                                   const controllers::ControllerRegistry& registry) {
  const Node& name = *controller.get("name");
  const std::string path = controller.key_path("name");
  if (name.kind != Node::Kind::kScalar)
    throw ScenarioError(name.where, path, std::string("got ") + describe(name.kind),
                        "the name of a built-in controller (wiper control list)");
  const ControllerInfo* info = registry.find(name.scalar);
  if (!info)
    throw ScenarioError(name.where, path, "unknown controller '" + name.scalar + "'",
                        "a built-in controller (wiper control list) or controller.plugin",
                        controllers::nearest_name(name.scalar, registry.names()).value_or(""));
  if (std::find(info->plants.begin(), info->plants.end(), plant.kind) == info->plants.end())
    throw ScenarioError(name.where, path,
                        name.scalar + " does not apply to the " + to_string(plant.kind) + " plant",
                        std::string("a controller for the ") + to_string(plant.kind) +
                            " plant (wiper control list)");
  return *info;
}

std::string range_text(const ParameterSpec& spec) {
  std::string text = Range{spec.min, spec.max, kClosed, kClosed, spec.unit}.text();
  for (const std::string& symbol : spec.symbols) text.append(" or ").append(symbol);
  return text;
}

}  // namespace

void check_parameter(const ParameterSpec& spec, const Node& value, const std::string& path) {
  const std::string expected = "a number in " + range_text(spec);
  if (value.kind != Node::Kind::kScalar)
    throw ScenarioError(value.where, path, std::string("got ") + describe(value.kind), expected);
  const std::string& text = value.scalar;
  if (std::find(spec.symbols.begin(), spec.symbols.end(), text) != spec.symbols.end()) return;
  double number = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), number);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(number))
    throw ScenarioError(value.where, path, "got '" + text + "'", expected);
  if (!(number >= spec.min && number <= spec.max))
    throw ScenarioError(value.where, path, text + " is out of range", expected);
}

namespace {

// The given parameters, checked one by one against the declared `specs` (so
// that an error points at its line), then completed with the declared
// defaults. `listing` tells where the declarations are listed.
std::map<std::string, std::string> read_declared_parameters(const MapReader& controller, const std::string& name,
                                                            const std::vector<ParameterSpec>& specs,
                                                            const std::string& listing) {
  std::vector<std::string> names;
  for (const ParameterSpec& spec : specs) names.push_back(spec.name);
  const MapReader given(controller.get("parameters"), controller.key_path("parameters"), names,
                        controller.where(), "parameters of " + name + " (" + listing + ")");
  std::map<std::string, std::string> parameters;
  const Node* map = controller.get("parameters");
  if (map && map->kind == Node::Kind::kMap) {
    for (const MapEntry& entry : map->entries) {
      if (entry.value.is_null()) continue;
      const auto spec = std::find_if(specs.begin(), specs.end(),
                                     [&](const ParameterSpec& s) { return s.name == entry.key; });
      check_parameter(*spec, entry.value, given.key_path(entry.key));
      parameters[entry.key] = entry.value.scalar;
    }
  }
  // A parameter without a default (NaN: "not given", e.g. sinusoidal's
  // orbit phases) stays out of the resolved scenario unless it was given.
  for (const ParameterSpec& spec : specs)
    if (!parameters.count(spec.name) && !std::isnan(spec.default_value))
      parameters[spec.name] = format_number(spec.default_value);
  try {  // the registry's own check, which the runner will repeat
    controllers::validate_parameters(name, specs, parameters);
  } catch (const ParameterError& error) {
    throw ScenarioError(given.where(), given.path(), error.what(), "valid controller parameters");
  }
  return parameters;
}

std::map<std::string, std::string> read_plugin_parameters(const MapReader& controller) {
  std::map<std::string, std::string> parameters;
  const Node* map = controller.get("parameters");
  if (!map) return parameters;
  const std::string path = controller.key_path("parameters");
  if (map->kind != Node::Kind::kMap)
    throw ScenarioError(map->where, path, std::string("got ") + describe(map->kind),
                        "a map of parameter names to values");
  for (const MapEntry& entry : map->entries) {
    if (entry.value.is_null()) continue;
    if (entry.value.kind != Node::Kind::kScalar)
      throw ScenarioError(entry.value.where, join_key(path, entry.key),
                          std::string("got ") + describe(entry.value.kind), "a number or a word");
    parameters[entry.key] = entry.value.scalar;
  }
  return parameters;
}

// A name (plugin_search.h) is looked for in WIPER_PLUGIN_PATH; a path is
// relative to the file that names it (a --set: the working directory). Either
// is made absolute so that the resolved scenario finds it from anywhere.
std::string read_plugin_path(const MapReader& controller) {
  const Node& plugin = *controller.get("plugin");
  const std::string path = controller.key_path("plugin");
  if (plugin.kind != Node::Kind::kScalar || plugin.scalar.empty())
    throw ScenarioError(plugin.where, path, std::string("got ") + describe(plugin.kind),
                        "the path of a controller plugin (a shared library), or its name");
  if (controllers::is_plugin_name(plugin.scalar)) {
    try {
      return controllers::find_plugin_by_name(plugin.scalar);
    } catch (const ParameterError& error) {
      throw ScenarioError(plugin.where, path, error.what(),
                          "a plugin's name found in WIPER_PLUGIN_PATH (NAME.so or libNAME.so), or its path");
    }
  }
  fs::path file(plugin.scalar);
  if (file.is_relative() && plugin.where.line > 0)
    file = fs::path(plugin.where.file).parent_path() / file;
  file = fs::absolute(file).lexically_normal();
  std::error_code error;
  if (!fs::is_regular_file(file, error))
    throw ScenarioError(plugin.where, path,
                        "no such file '" + plugin.scalar + "' (looked for " + file.string() + ")",
                        "a controller plugin, relative to the scenario file that names it");
  return file.string();
}

// Where a plugin runs. A built-in is the program's own code, with no process
// of its own, and an in-process plugin has no call to time out: a key given
// there would be silently ignored, so it is refused instead.
void read_isolation(const MapReader& controller, ControllerSetup& setup) {
  using controllers::PluginIsolation;
  if (!setup.python_path.empty()) {
    read_python_isolation(controller, setup);
    return;
  }
  if (setup.plugin_path.empty()) {
    for (const char* key : {"isolation", "call_timeout_s"})
      controller.refuse(key, "applies only to controller.plugin",
                        std::string("controller.plugin, or no ") + key + " for a built-in controller");
    return;
  }
  const std::string process = to_string(PluginIsolation::kProcess);
  const std::string in_process = to_string(PluginIsolation::kInProcess);
  setup.isolation = controller.choice("isolation", {process, in_process}, process) == in_process
                        ? PluginIsolation::kInProcess
                        : PluginIsolation::kProcess;
  if (setup.isolation == PluginIsolation::kInProcess) {
    controller.refuse("call_timeout_s", "applies only to isolation: process",
                      "isolation: process, or no call_timeout_s (an in-process plugin is never timed out)");
    return;
  }
  // The plugin host's own bounds (PluginHostOptions::validate).
  setup.call_timeout_s = controller.number("call_timeout_s", {0, 3600, kOpen, kClosed, "s"}, setup.call_timeout_s);
}

void read_estimates(const MapReader& controller, const PlantSpec& plant, ControllerSetup& setup) {
  setup.restitution_estimate =
      controller.number("restitution_estimate", {0, 1, kClosed, kClosed, ""}, plant.restitution);
  setup.g_estimate_mps2 =
      controller.number("g_estimate_mps2", {0, 100, kOpen, kClosed, "m/s^2"}, plant.g_mps2);
  setup.theta_estimate_rad = plant.theta_rad;
  if (plant.kind != PlantKind::kWiper) {
    controller.refuse("theta_estimate_deg",
                      std::string("does not apply to the ") + to_string(plant.kind) + " plant",
                      "theta_estimate_deg only for the wiper plant");
    return;
  }
  if (const auto theta = controller.optional_number("theta_estimate_deg", {0, 90, kOpen, kOpen, "deg"}))
    setup.theta_estimate_rad = deg_to_rad(*theta);
}

const std::vector<std::string>& controller_keys() {
  static const std::vector<std::string> keys = {"name",       "plugin",       "isolation",
                                                "call_timeout_s", "parameters", "tick_s",
                                                "restitution_estimate", "g_estimate_mps2", "theta_estimate_deg",
                                                "python",     "class"};
  return keys;
}

}  // namespace

std::map<std::string, std::string> check_plugin_description(const Node& tree, const PlantSpec& plant,
                                                            const controllers::PluginDescription& description,
                                                            const std::string& library_path) {
  const MapEntry* section = tree.kind == Node::Kind::kMap ? tree.entry("controller") : nullptr;
  const MapReader controller(section ? &section->value : nullptr, "controller", controller_keys(), tree.where);
  const std::string listing = "wiper control list --plugin " + library_path;
  const auto& plants = description.plants;
  if (!plants.empty() && std::find(plants.begin(), plants.end(), plant.kind) == plants.end()) {
    std::string allowed;
    for (PlantKind kind : plants) allowed += (allowed.empty() ? "" : ", ") + std::string(to_string(kind));
    controller.fail("plugin", description.name + " does not apply to the " + to_string(plant.kind) + " plant",
                    "a controller for the " + std::string(to_string(plant.kind)) + " plant (it applies to: " +
                        allowed + "; " + listing + ")");
  }
  if (!controllers::has_parameter_table(description)) return read_plugin_parameters(controller);
  return read_declared_parameters(controller, description.name, description.parameters, listing);
}

ControllerSetup read_controller(const MapReader& root, const PlantSpec& plant,
                                const controllers::ControllerRegistry& registry,
                                const ControllerInfo*& info) {
  const MapReader controller(&root.require("controller", "a map with a name (or a plugin) and parameters"),
                             "controller",
                             controller_keys(), root.where());
  ControllerSetup setup;
  info = nullptr;
  if (controller.get("name") && controller.get("plugin"))
    controller.fail("plugin", "given with controller.name", "either a built-in name or a plugin, not both");
  for (const char* other : {"name", "plugin"})
    if (controller.get(other) && controller.get("python"))
      controller.fail("python", std::string("given with controller.") + other,
                      std::string("either a Python controller or controller.") + other + ", not both");
  if (!controller.get("python"))
    controller.refuse("class", "applies only to controller.python",
                      "controller.python, or no class (the class of a Python controller's file)");
  if (controller.get("name")) {
    info = &read_builtin(controller, plant, registry);
    setup.name = info->name;
    setup.parameters = read_declared_parameters(controller, info->name, info->parameters, "wiper control list");
  } else if (controller.get("plugin")) {
    setup.plugin_path = read_plugin_path(controller);
    setup.parameters = read_plugin_parameters(controller);
  } else if (controller.get("python")) {
    read_python_source(controller, setup);
    setup.parameters = read_plugin_parameters(controller);
  } else {
    throw ScenarioError(controller.where(), controller.key_path("name"), "missing required key",
                        "a built-in controller (wiper control list), controller.plugin or controller.python");
  }
  read_isolation(controller, setup);
  setup.tick_s = controller.number("tick_s", {0, 0.1, kOpen, kClosed, "s"}, 1e-3);
  read_estimates(controller, plant, setup);
  return setup;
}

}  // namespace wiper::scenario

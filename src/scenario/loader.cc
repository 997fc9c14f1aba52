#include "scenario/loader.h"

#include <algorithm>
#include <cctype>
#include <limits>

#include "controllers/plugin_launch.h"
#include "scenario/backends.h"
#include "scenario/sections.h"

namespace wiper::scenario {

namespace {

const std::vector<std::string> kTopKeys = {"name",       "description", "seed",    "plant",
                                           "motors",     "sensor",      "controller", "reference",
                                           "initial",    "stop",        "output"};

bool name_character(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
}

// The name defaults to the file's stem, made a valid name: the user did not
// write it, so it cannot be refused.
std::string read_name(const MapReader& root, std::string fallback) {
  std::replace_if(fallback.begin(), fallback.end(), [](char c) { return !name_character(c); }, '-');
  if (fallback.empty()) fallback = "scenario";
  const std::string name = root.text("name", fallback);
  if (name.empty() || !std::all_of(name.begin(), name.end(), name_character))
    root.fail("name", "got '" + name + "'",
              "a name of letters, digits, '.', '_' and '-' (it names the output directory)");
  return name;
}

const Node* find_path(const Node& tree, std::initializer_list<const char*> keys) {
  const Node* node = &tree;
  for (const char* key : keys) {
    const MapEntry* entry = node->kind == Node::Kind::kMap ? node->entry(key) : nullptr;
    if (!entry) return nullptr;
    node = &entry->value;
  }
  return node;
}

// A built-in may refuse at creation what its declared ranges allow (a
// combination, a reference it cannot track): create it once, now, so that
// the refusal comes before the run, located at the parameter it names.
void check_creation(const Node& tree, const Scenario& scenario,
                    const controllers::ControllerRegistry& registry) {
  try {
    registry.create(controller_spec(scenario), scenario.plant.kind);
  } catch (const ParameterError& error) {
    const std::string prefix = scenario.controller.name + ".";
    std::string key = "controller";
    const Node* node = find_path(tree, {"controller"});
    if (error.name().rfind(prefix, 0) == 0) {
      const std::string parameter = error.name().substr(prefix.size());
      if (const Node* found = find_path(tree, {"controller", "parameters", parameter.c_str()})) {
        node = found;
        key = "controller.parameters." + parameter;
      }
    } else if (error.name().rfind("reference", 0) == 0 && find_path(tree, {"reference"})) {
      node = find_path(tree, {"reference"});
      key = "reference";
    }
    throw ScenarioError(node ? node->where : tree.where, key, error.what(),
                        "what the controller accepts (wiper control list)");
  }
}

// Loading is the only way to know that a plugin works, what it applies to and
// which parameters it takes. It is loaded where the run will load it: in its
// own process, a plugin that crashes or blocks while it loads is a refusal
// here. Its description is checked as a built-in's registration is (plant,
// parameters at their lines), then it is created once, as the run will.
void check_plugin(const Node& tree, const Scenario& scenario) {
  const controllers::ControllerSpec spec = controller_spec(scenario);
  const Node* plugin = find_path(tree, {"controller", "plugin"});
  const SourceLocation& where = plugin ? plugin->where : tree.where;
  controllers::PluginDescription description;
  try {
    description = controllers::describe_plugin(spec.plugin_path, spec.plugin_launch);
  } catch (const ParameterError& error) {
    throw ScenarioError(where, "controller.plugin", error.what(), "a plugin that loads");
  }
  const auto parameters = check_plugin_description(tree, scenario.plant, description, spec.plugin_path);
  try {
    controllers::load_plugin(spec.plugin_path, parameters, spec.plugin_launch, scenario.plant.kind);
  } catch (const ParameterError& error) {
    std::string key = "controller.plugin";
    const Node* node = plugin;
    const std::string prefix = description.name + ".";
    if (!description.name.empty() && error.name().rfind(prefix, 0) == 0) {
      const std::string parameter = error.name().substr(prefix.size());
      if (const Node* found = find_path(tree, {"controller", "parameters", parameter.c_str()})) {
        node = found;
        key = "controller.parameters." + parameter;
      }
    }
    throw ScenarioError(node ? node->where : tree.where, key, error.what(),
                        "a plugin that loads and accepts its parameters");
  }
}

}  // namespace

Scenario scenario_from_tree(const Node& tree, const std::string& default_name) {
  const MapReader root(&tree, "", kTopKeys, tree.where);
  Scenario scenario;
  scenario.name = read_name(root, default_name);
  scenario.description = root.text("description", "");
  scenario.seed = static_cast<std::uint64_t>(
      root.integer("seed", 0, std::numeric_limits<long long>::max(), 1));
  scenario.plant = read_plant(root);
  scenario.motors = read_motors(root, scenario.plant);
  scenario.sensor = read_sensor(root, scenario.plant, scenario.seed);
  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  const controllers::ControllerInfo* info = nullptr;
  scenario.controller = read_controller(root, scenario.plant, registry, info);
  scenario.reference = read_reference(root, scenario.plant, info);
  if (info) check_creation(tree, scenario, registry);
  scenario.initial = read_initial(root, scenario.plant);
  scenario.stop = read_stop(root);
  scenario.output = read_output(root, scenario.name);
  return scenario;
}

void check_runnable(const Node& tree, const Scenario& scenario) {
  const PlantSpec& plant = scenario.plant;
  const BackendEntry* entry = find_backend(plant.kind, plant.backend);
  if (!entry || !entry->runs) {
    const Node* backend = find_path(tree, {"plant", "backend"});
    throw ScenarioError(backend ? backend->where : tree.where, "plant.backend",
                        std::string(to_string(plant.backend)) + " is not available yet for the " +
                            to_string(plant.kind) + " plant",
                        "a backend that runs now: " + runnable_backends_text());
  }
  if (!scenario.controller.python_path.empty()) {
    check_python_controller(tree, scenario);
    return;
  }
  if (scenario.controller.plugin_path.empty()) return;
  check_plugin(tree, scenario);
}

Scenario load_scenario(const std::filesystem::path& file, const LoadOptions& options) {
  Node tree = load_tree(file);
  for (const std::string& assignment : options.overrides) apply_override(tree, assignment);
  const Scenario scenario = scenario_from_tree(tree, file.stem().string());
  if (options.check_runnable) check_runnable(tree, scenario);
  return scenario;
}

}  // namespace wiper::scenario

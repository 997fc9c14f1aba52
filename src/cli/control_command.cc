#include "cli/control_command.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/analysis_report.h"
#include "cli/control_figures.h"
#include "cli/exit_codes.h"
#include "controllers/plugin_launch.h"
#include "controllers/plugin_search.h"
#include "controllers/python_controller.h"
#include "controllers/registry.h"
#include "report/text_table.h"

namespace wiper::cli {

namespace {

Json parameter_list(const std::vector<controllers::ParameterSpec>& specs) {
  Json parameters = Json::array();
  for (const controllers::ParameterSpec& p : specs)
    parameters.push_back({{"name", p.name}, {"unit", p.unit}, {"default", p.default_value},
                          {"min", p.min}, {"max", p.max}, {"symbols", p.symbols},
                          {"description", p.description}});
  return parameters;
}

// One plugin, described by its own plugin host (controllers/plugin_host.h):
// listing a plugin runs none of its code in this program.
Json plugin_list(const std::string& given) {
  const std::string path = controllers::is_plugin_name(given) ? controllers::find_plugin_by_name(given)
                                                               : std::filesystem::absolute(given).string();
  const controllers::PluginDescription description = controllers::describe_plugin(path, {});
  Json plants = Json::array();
  for (PlantKind kind : description.plants) plants.push_back(to_string(kind));
  if (description.plants.empty())
    for (PlantKind kind : {PlantKind::kBall, PlantKind::kSquareWedge, PlantKind::kWiper}) plants.push_back(to_string(kind));
  const std::string summary = "plugin " + path + ", ABI " + std::to_string(description.abi_version) +
                              (controllers::has_parameter_table(description)
                                   ? ""
                                   : " (it checks its own parameters: none declared)");
  return Json::array({{{"name", description.name},
                       {"summary", summary},
                       {"library", path},
                       {"abi_version", description.abi_version},
                       {"plants", plants},
                       {"parameters", parameter_list(description.parameters)}}});
}

// One Python controller class, described by its own Python host
// (controllers/python_controller.h).
Json python_list(const std::string& given, const std::string& class_name) {
  const std::string path = std::filesystem::absolute(given).lexically_normal().string();
  const controllers::PluginDescription description =
      controllers::describe_python_controller(path, class_name, {});
  Json plants = Json::array();
  for (PlantKind kind : description.plants) plants.push_back(to_string(kind));
  if (description.plants.empty())
    for (PlantKind kind : {PlantKind::kBall, PlantKind::kSquareWedge, PlantKind::kWiper}) plants.push_back(to_string(kind));
  return Json::array({{{"name", description.name},
                       {"summary", "Python controller " + path},
                       {"python", path},
                       {"plants", plants},
                       {"parameters", parameter_list(description.parameters)}}});
}

Json controller_list() {
  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  Json list = Json::array();
  for (const std::string& name : registry.names()) {
    const controllers::ControllerInfo& info = *registry.find(name);
    Json plants = Json::array();
    for (PlantKind kind : info.plants) plants.push_back(to_string(kind));
    list.push_back({{"name", name}, {"summary", info.summary}, {"plants", plants},
                    {"parameters", parameter_list(info.parameters)}});
  }
  return list;
}

std::string list_text(const Json& list) {
  std::string text;
  for (const Json& controller : list) {
    std::string plants;
    for (const Json& p : controller["plants"]) plants += (plants.empty() ? "" : ", ") + p.get<std::string>();
    text += controller["name"].get<std::string>() + " (" + plants + "): " +
            controller["summary"].get<std::string>() + "\n";
    report::TextTable table({"  parameter", "default", "range", "unit", "meaning"});
    for (const Json& p : controller["parameters"]) {
      std::string range = "[" + report::fixed_digits(p["min"].get<double>()) + ", " +
                          report::fixed_digits(p["max"].get<double>()) + "]";
      for (const Json& symbol : p["symbols"]) range += " | " + symbol.get<std::string>();
      table.add_row({"  " + p["name"].get<std::string>(), report::fixed_digits(p["default"].get<double>()),
                     range, p["unit"].get<std::string>(), p["description"].get<std::string>()});
    }
    text += table.to_string() + "\n";
  }
  return text;
}

}  // namespace

void register_control_command(CLI::App& parent, std::function<int()>& action) {
  CLI::App* control = parent.add_subcommand(
      "control", "Controllers that see only impact times, on the analytic plants");
  control->require_subcommand(1);
  auto json = std::make_shared<bool>(false);
  auto plugin = std::make_shared<std::string>();
  CLI::App* list = control->add_subcommand("list", "The built-in controllers and their parameters");
  list->add_flag("--json", *json, "print machine-readable JSON instead of tables");
  list->add_option("--plugin", *plugin,
                   "list this plugin instead (a shared library's path, or a name found in WIPER_PLUGIN_PATH)");
  auto python = std::make_shared<std::string>();
  auto python_class = std::make_shared<std::string>();
  list->add_option("--python", *python, "list this Python controller instead (a Python file, docs/python-controllers.md)")
      ->excludes("--plugin");
  list->add_option("--class", *python_class, "with --python: the class, when the file holds several")
      ->needs("--python");
  list->callback([&action, json, plugin, python, python_class] {
    action = [json, plugin, python, python_class] {
      const Json controllers = !python->empty()   ? python_list(*python, *python_class)
                               : !plugin->empty() ? plugin_list(*plugin)
                                                  : controller_list();
      std::cout << (*json ? controllers.dump(2) + "\n" : list_text(controllers));
      return kExitOk;
    };
  });
  register_control_figure(*control, action);
}

}  // namespace wiper::cli

#include "cli/control_command.h"

#include <iostream>
#include <memory>

#include "cli/analysis_report.h"
#include "cli/control_figures.h"
#include "cli/exit_codes.h"
#include "controllers/registry.h"
#include "report/text_table.h"

namespace wiper::cli {

namespace {

Json controller_list() {
  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  Json list = Json::array();
  for (const std::string& name : registry.names()) {
    const controllers::ControllerInfo& info = *registry.find(name);
    Json plants = Json::array();
    for (PlantKind kind : info.plants) plants.push_back(to_string(kind));
    Json parameters = Json::array();
    for (const controllers::ParameterSpec& p : info.parameters)
      parameters.push_back({{"name", p.name}, {"unit", p.unit}, {"default", p.default_value},
                            {"min", p.min}, {"max", p.max}, {"symbols", p.symbols},
                            {"description", p.description}});
    list.push_back({{"name", name}, {"summary", info.summary}, {"plants", plants},
                    {"parameters", parameters}});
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
  CLI::App* list = control->add_subcommand("list", "The built-in controllers and their parameters");
  list->add_flag("--json", *json, "print machine-readable JSON instead of tables");
  list->callback([&action, json] {
    action = [json] {
      const Json controllers = controller_list();
      std::cout << (*json ? controllers.dump(2) + "\n" : list_text(controllers));
      return kExitOk;
    };
  });
  register_control_figure(*control, action);
}

}  // namespace wiper::cli

#include "controllers/plugin_description.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/parameter_error.h"

namespace wiper::controllers {

bool has_parameter_table(const PluginDescription& description) { return description.abi_version >= 2; }

std::map<std::string, std::string> complete_plugin_parameters(
    const PluginDescription& description, const std::map<std::string, std::string>& given) {
  if (!has_parameter_table(description)) return given;
  const ParameterValues values = validate_parameters(description.name, description.parameters, given);
  std::map<std::string, std::string> complete;
  for (const ParameterSpec& spec : description.parameters) {
    const auto found = given.find(spec.name);
    if (found != given.end()) {
      complete[spec.name] = found->second;
    } else if (!std::isnan(spec.default_value)) {
      char text[40];
      std::snprintf(text, sizeof text, "%.17g", values.number(spec.name));
      complete[spec.name] = text;
    }
  }
  return complete;
}

void require_plugin_plant(const PluginDescription& description, PlantKind plant) {
  const auto& plants = description.plants;
  if (plants.empty() || std::find(plants.begin(), plants.end(), plant) != plants.end()) return;
  std::string allowed;
  for (PlantKind kind : plants) allowed += (allowed.empty() ? "" : ", ") + std::string(to_string(kind));
  throw ParameterError("controller", description.name, "a plant among: " + allowed,
                       std::string("it does not apply to the ") + to_string(plant) + " plant");
}

void check_parameter_table(const std::vector<ParameterSpec>& table, const std::string& key,
                           const std::string& source) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < table.size(); ++i) {
    const ParameterSpec& spec = table[i];
    const std::string entry = "parameter " + std::to_string(i) + (spec.name.empty() ? "" : " (" + spec.name + ")");
    auto refuse = [&](const std::string& problem) {
      throw ParameterError(key, source, "a well-formed parameter table", entry + ": " + problem);
    };
    if (spec.name.empty()) refuse("its name is empty");
    if (!names.insert(spec.name).second) refuse("its name is declared twice");
    if (!std::isfinite(spec.min) || !std::isfinite(spec.max))
      refuse("its range [" + format_number(spec.min) + ", " + format_number(spec.max) + "] is not finite");
    if (spec.min > spec.max)
      refuse("min " + format_number(spec.min) + " > max " + format_number(spec.max));
    if (!std::isnan(spec.default_value) && !(spec.default_value >= spec.min && spec.default_value <= spec.max))
      refuse("default " + format_number(spec.default_value) + " outside [" + format_number(spec.min) + ", " +
             format_number(spec.max) + "]");
  }
}

}  // namespace wiper::controllers

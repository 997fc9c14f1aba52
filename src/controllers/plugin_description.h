#pragma once
// What an external controller says about itself before it is created: its
// name, the ABI it was built for, the plants it applies to and its parameter
// table. A C plugin of ABI 2 and a Python controller declare a table, and the
// program then validates the user's parameters exactly as a built-in's
// (controllers/parameters.h): same checks, same messages. An ABI-1 plugin
// declares nothing and parses its own parameters.

#include <map>
#include <string>
#include <vector>

#include "controllers/parameters.h"
#include "core/control_types.h"

namespace wiper::controllers {

struct PluginDescription {
  std::string name;                        // the plugin's own name
  int abi_version = 1;                     // 1 or 2
  std::vector<PlantKind> plants;           // empty: any plant
  std::vector<ParameterSpec> parameters;   // ABI 1: empty (the plugin validates its own)
};

// True when the plugin declares its parameters (ABI 2 or Python).
bool has_parameter_table(const PluginDescription& description);

// For a table: validates `given` exactly as a built-in's parameters
// (validate_parameters, controller name = description.name; ParameterError)
// and returns every declared parameter's text, defaults filled in (%.17g); an
// optional parameter (NaN default) that was not given stays out. ABI 1:
// returns `given` unchanged.
std::map<std::string, std::string> complete_plugin_parameters(
    const PluginDescription& description, const std::map<std::string, std::string>& given);

// Refuses (ParameterError "controller", ...) a plugin that does not apply to `plant`.
void require_plugin_plant(const PluginDescription& description, PlantKind plant);

// Refuses (ParameterError naming `key` and `source`, the entry and what is
// wrong with it) a table a plugin could not mean: an empty or duplicate name,
// min > max, a non-finite bound, a default outside the range.
void check_parameter_table(const std::vector<ParameterSpec>& table, const std::string& key,
                           const std::string& source);

}  // namespace wiper::controllers

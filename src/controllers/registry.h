#pragma once
// Controllers by name. Built-ins are registered by an explicit call
// (register_builtin_controllers), never by static initialisers, which a linker
// silently drops from static libraries. External controllers come from shared
// libraries through the C ABI of wiper/controller_abi.h (plugin_launch.h).

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "controllers/parameters.h"
#include "controllers/plugin_launch.h"
#include "controllers/reference.h"

namespace wiper::controllers {

struct ControllerSpec {
  std::string name;                               // a registered name...
  std::string plugin_path;                        // ...or an external plugin (wiper/controller_abi.h)
  std::string python_path, python_class;          // ...or a Python controller (python_controller.h)
  PluginLaunch plugin_launch;                     // how the plugin is run (plugin_launch.h)
  std::map<std::string, std::string> parameters;  // name -> text, validated on creation
  ReferenceSchedule reference;                    // for tracking controllers
};

struct ControllerInfo {
  std::string name;
  std::string summary;             // one line, with the thesis equations
  std::vector<PlantKind> plants;   // where it applies
  std::vector<ParameterSpec> parameters;
  bool needs_reference = false;
  bool needs_flight_times = false;
  std::function<std::unique_ptr<Controller>(const ParameterValues&, const ReferenceSchedule&)> create;
};

class ControllerRegistry {
 public:
  void add(ControllerInfo info);
  const ControllerInfo* find(const std::string& name) const;
  std::vector<std::string> names() const;
  // Validates the spec for `plant` (unknown name, wrong plant, bad parameter or
  // reference: ParameterError) and creates the controller; with a plugin_path,
  // loads the external controller instead, as spec.plugin_launch says (its
  // parameters validated against its own table, plugin_description.h); with
  // a python_path, runs the Python controller in its own process
  // (python_controller.h, plugin_launch.host's timeouts).
  std::unique_ptr<Controller> create(const ControllerSpec& spec, PlantKind plant) const;

 private:
  std::map<std::string, ControllerInfo> infos_;
};

// Adds every built-in controller (builtin_controllers.cc).
void register_builtin_controllers(ControllerRegistry& registry);

}  // namespace wiper::controllers

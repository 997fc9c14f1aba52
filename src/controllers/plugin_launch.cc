#include "controllers/plugin_launch.h"

#include "controllers/plugin_controller.h"

namespace wiper::controllers {

const char* to_string(PluginIsolation isolation) {
  switch (isolation) {
    case PluginIsolation::kProcess: return "process";
    case PluginIsolation::kInProcess: return "in-process";
  }
  return "?";
}

std::unique_ptr<Controller> load_plugin(const std::string& library_path,
                                        const std::map<std::string, std::string>& parameters,
                                        const PluginLaunch& launch) {
  if (launch.isolation == PluginIsolation::kInProcess) return load_plugin_controller(library_path, parameters);
  return load_isolated_plugin_controller(library_path, parameters, launch.host);
}

}  // namespace wiper::controllers

#include "controllers/plugin_launch.h"

#include "controllers/plugin_controller.h"
#include "controllers/plugin_library.h"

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
                                        const PluginLaunch& launch, PlantKind plant) {
  if (launch.isolation == PluginIsolation::kInProcess) return load_plugin_controller(library_path, parameters, plant);
  return load_isolated_plugin_controller(library_path, parameters, launch.host, plant);
}

PluginDescription describe_plugin(const std::string& library_path, const PluginLaunch& launch) {
  if (launch.isolation == PluginIsolation::kInProcess) return PluginLibrary::open(library_path)->description();
  return describe_plugin_host(c_plugin_host_argv(library_path), launch.host);
}

}  // namespace wiper::controllers

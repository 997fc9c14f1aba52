#include "controllers/plugin_controller.h"

#include "controllers/plugin_library.h"

namespace wiper::controllers {

std::unique_ptr<Controller> load_plugin_controller(const std::string& library_path,
                                                   const std::map<std::string, std::string>& parameters,
                                                   PlantKind plant) {
  const auto library = PluginLibrary::open(library_path);
  require_plugin_plant(library->description(), plant);
  return library->create(complete_plugin_parameters(library->description(), parameters));
}

}  // namespace wiper::controllers

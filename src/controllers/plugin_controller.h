#pragma once
// An external controller loaded into this process (isolation: in-process):
// the shared library opened (plugin_library.h), refused if it does not apply
// to `plant`, its parameters completed and validated as a built-in's when it
// declares them (ABI 2, plugin_description.h), and an instance created.
// Every refusal is a ParameterError naming the library or the parameter.

#include <map>
#include <memory>
#include <string>

#include "controllers/controller.h"
#include "core/control_types.h"

namespace wiper::controllers {

std::unique_ptr<Controller> load_plugin_controller(const std::string& library_path,
                                                   const std::map<std::string, std::string>& parameters,
                                                   PlantKind plant);

}  // namespace wiper::controllers

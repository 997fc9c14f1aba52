#pragma once
// External controllers: a shared library implementing the C ABI of
// plugin_abi.h, loaded at run time and wrapped as a Controller. Refusals are
// ParameterErrors naming the library: a file that does not load (with the
// loader's reason), a missing entry point, another ABI version, parameters the
// plugin rejects.

#include <map>
#include <memory>
#include <string>

#include "controllers/controller.h"

namespace wiper::controllers {

std::unique_ptr<Controller> load_plugin_controller(
    const std::string& library_path, const std::map<std::string, std::string>& parameters);

}  // namespace wiper::controllers

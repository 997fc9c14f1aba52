#include "controllers/registry.h"

#include <algorithm>
#include <stdexcept>

#include "controllers/plugin_launch.h"
#include "controllers/python_controller.h"
#include "core/parameter_error.h"

namespace wiper::controllers {

void ControllerRegistry::add(ControllerInfo info) {
  if (infos_.count(info.name)) throw std::logic_error("controller registered twice: " + info.name);
  const std::string name = info.name;
  infos_.emplace(name, std::move(info));
}

const ControllerInfo* ControllerRegistry::find(const std::string& name) const {
  const auto found = infos_.find(name);
  return found == infos_.end() ? nullptr : &found->second;
}

std::vector<std::string> ControllerRegistry::names() const {
  std::vector<std::string> names;
  for (const auto& [name, info] : infos_) names.push_back(name);
  return names;
}

std::unique_ptr<Controller> ControllerRegistry::create(const ControllerSpec& spec,
                                                       PlantKind plant) const {
  if (!spec.python_path.empty())
    return load_python_controller(spec.python_path, spec.python_class, spec.parameters, spec.plugin_launch.host,
                                  plant);
  if (!spec.plugin_path.empty()) return load_plugin(spec.plugin_path, spec.parameters, spec.plugin_launch, plant);
  const ControllerInfo* info = find(spec.name);
  if (!info) {
    const auto suggestion = nearest_name(spec.name, names());
    std::string allowed = "one of:";
    for (const std::string& name : names()) allowed += " " + name;
    throw ParameterError("controller", "'" + spec.name + "'", allowed,
                         suggestion ? "unknown controller; did you mean " + *suggestion + "?"
                                    : "unknown controller");
  }
  if (std::find(info->plants.begin(), info->plants.end(), plant) == info->plants.end()) {
    std::string allowed;
    for (PlantKind kind : info->plants) allowed += (allowed.empty() ? "" : ", ") + std::string(to_string(kind));
    throw ParameterError("controller", spec.name, "a plant among: " + allowed,
                         std::string("it does not apply to the ") + to_string(plant) + " plant");
  }
  const ParameterValues values = validate_parameters(spec.name, info->parameters, spec.parameters);
  if (info->needs_reference) validate(spec.reference, info->needs_flight_times);
  return info->create(values, spec.reference);
}

}  // namespace wiper::controllers

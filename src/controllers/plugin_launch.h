#pragma once
// How an external controller is run, and the functions that run it so.
//
//   kProcess    in the plugin host (plugin_host.h): a separate executable per
//               plugin, started by exec, so that a plugin that crashes or
//               blocks ends the run as a controller fault instead of ending
//               or hanging the program, and sees only what the protocol
//               sends it. Costs a round trip between processes per call.
//   kInProcess  loaded into this process (plugin_controller.h): no round
//               trip, but the program shares the plugin's fate, and the
//               plugin can read the program's memory.
//
// kProcess is the default: a plugin is code the program did not write.

#include <map>
#include <memory>
#include <string>

#include "controllers/controller.h"
#include "controllers/plugin_description.h"
#include "controllers/plugin_host.h"

namespace wiper::controllers {

enum class PluginIsolation { kProcess, kInProcess };
const char* to_string(PluginIsolation isolation);  // "process", "in-process"

struct PluginLaunch {
  PluginIsolation isolation = PluginIsolation::kProcess;
  PluginHostOptions host;  // read with kProcess only
};

// Refusals at load are ParameterErrors either way (plugin_controller.h,
// plugin_host.h), with the same messages; faults during a run are exceptions
// from the calls.
std::unique_ptr<Controller> load_plugin(const std::string& library_path,
                                        const std::map<std::string, std::string>& parameters,
                                        const PluginLaunch& launch, PlantKind plant);

// What the library says about itself, read where `launch` would run it.
PluginDescription describe_plugin(const std::string& library_path, const PluginLaunch& launch);

}  // namespace wiper::controllers

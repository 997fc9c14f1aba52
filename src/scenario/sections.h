#pragma once
// The loader's readers, one per section of the scenario file (internal).
// Each takes the top-level reader, reads its section strictly (reader.h) and
// returns the typed part of the Scenario; later sections may depend on
// earlier ones (the plant decides which keys apply, the controller whether a
// reference is needed).

#include "controllers/plugin_description.h"
#include "controllers/registry.h"
#include "scenario/reader.h"
#include "scenario/scenario.h"

namespace wiper::scenario {

PlantSpec read_plant(const MapReader& root);                                  // read_plant.cc
MotorSpec read_motors(const MapReader& root, const PlantSpec& plant);         // read_plant.cc
// The seed defaults to the scenario's; the plant decides whether an accelerometer can listen.
SensorSpec read_sensor(const MapReader& root, const PlantSpec& plant, std::uint64_t seed);  // read_sensor.cc

// `info` is set to the built-in's registration (nullptr for a plugin).
ControllerSetup read_controller(const MapReader& root, const PlantSpec& plant,
                                const controllers::ControllerRegistry& registry,
                                const controllers::ControllerInfo*& info);  // read_controller.cc
// A plugin, once loaded (scenario/loader.cc, check_runnable): refuses, at the
// offending key of `tree`, a plugin that does not apply to the plant, and
// checks the given parameters against the plugin's table exactly as a
// built-in's (at their lines); returns them completed with its defaults (an
// ABI-1 plugin: as given).
std::map<std::string, std::string> check_plugin_description(const Node& tree, const PlantSpec& plant,
                                                            const controllers::PluginDescription& description,
                                                            const std::string& library_path);
// controller.python and controller.class (the file made absolute, relative to
// the scenario file that names it), and where it runs: always its own
// process, so isolation: in-process is refused.  // read_python_controller.cc
void read_python_source(const MapReader& controller, ControllerSetup& setup);
void read_python_isolation(const MapReader& controller, ControllerSetup& setup);
// One parameter's value against its declaration, as for a built-in (the same
// messages, at the value).  // read_controller.cc
void check_parameter(const controllers::ParameterSpec& spec, const Node& value, const std::string& path);
// check_runnable's part for a Python controller: described (refusals at
// controller.python), its plants and the given parameters checked against its
// declared table with a built-in's messages, then created.  // read_python_controller.cc
void check_python_controller(const Node& tree, const Scenario& scenario);
controllers::ReferenceSchedule read_reference(const MapReader& root, const PlantSpec& plant,
                                              const controllers::ControllerInfo* info);  // read_reference.cc

InitialCondition read_initial(const MapReader& root, const PlantSpec& plant);  // read_run.cc
StopCondition read_stop(const MapReader& root);                                 // read_run.cc
OutputSpec read_output(const MapReader& root, const std::string& name);        // read_run.cc

// The names used in files.
const std::vector<std::string>& plant_kind_names();  // wiper, square-wedge, ball
PlantKind plant_kind_from(const std::string& name);
const std::vector<std::string>& backend_names();     // physics, exact-planar, exact, map
Backend backend_from(const std::string& name);
const std::vector<std::string>& output_item_names();
OutputItem output_item_from(const std::string& name);

}  // namespace wiper::scenario

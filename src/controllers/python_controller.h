#pragma once
// Python controllers: a class written with the pure-Python module
// wiper_control (python/wiper_control/, docs/python-controllers.md), run in a
// python3 process of its own that speaks the plugin host's protocol
// (plugin_host.h): the same timeouts, crash reports, refusals and parameter
// validation as a C plugin in the plugin host. It is never loaded in process.
//
//   interpreter  $WIPER_PYTHON, else /usr/bin/python3, started as
//                `python3 -I -B -c BOOTSTRAP --socket N --file LAW.py [--class NAME]`:
//                -I so that the user's environment (PYTHONPATH, user site)
//                cannot change what runs, -B so that nothing is written
//                beside the law; BOOTSTRAP puts the wiper_control directory
//                on sys.path and calls wiper_control.host.main()
//   wiper_control installed: ../${WIPER_INSTALL_PYTHONDIR} from this
//                program's executable (/proc/self/exe); in the build tree,
//                the source tree's python/ directory
//
// Messages name the controller "python LAW.py"; a failure inside the law
// names its file, line and method (wiper_control/faults.py).

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "controllers/plugin_description.h"
#include "controllers/plugin_host.h"

namespace wiper::controllers {

// The directory holding wiper_control/ (see above); ParameterError naming
// where it looked when there is none.
std::string find_wiper_control_directory();

// The interpreter: $WIPER_PYTHON or /usr/bin/python3; ParameterError when it
// is not an executable file.
std::string find_python_interpreter();

// The Python host's argv for the class `class_name` ("": the file's only
// controller class) of the file at `file`.
std::vector<std::string> python_host_argv(const std::string& file, const std::string& class_name);

// The host's options for this file: kind "python", the file named.
PluginHostOptions python_host_options(const std::string& file, PluginHostOptions options);

std::unique_ptr<Controller> load_python_controller(const std::string& file, const std::string& class_name,
                                                   const std::map<std::string, std::string>& parameters,
                                                   const PluginHostOptions& options, PlantKind plant);

// What the class declares (name, plants, parameter table), from a host
// started for the purpose and let go.
PluginDescription describe_python_controller(const std::string& file, const std::string& class_name,
                                             const PluginHostOptions& options);

}  // namespace wiper::controllers

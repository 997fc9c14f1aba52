#pragma once
// External controllers run in a separate host process (the plugin host), so
// that a plugin that crashes (SIGSEGV, abort) or blocks forever cannot take
// the program down with it, and so that it cannot read what the program
// knows. The host is its own executable, started by fork and exec: its
// process holds only its command line and what the protocol sends it
// (plugin_host_protocol.h): the plant's nominal constants, measured impacts
// and the arms' own sensors, never the scenario, the true restitution or the
// puck. The barrier is a process wall, not a convention of the API; the
// plugin still runs with the user's rights (it can open any file the user
// can).
//
// Two hosts speak the protocol: the C host, wiper-plugin-host (src/plugin_host/,
// built next to the wiper program and installed to libexec/wiper), which
// loads a shared library; and the Python host, which runs a Python class.
// launch_plugin_host starts either from its argv.
//
//   refusals at load    ParameterError, as in process: a library that does
//                       not load, another ABI, a malformed parameter table,
//                       a plant it does not apply to, parameters outside
//                       their declared ranges (the messages of a built-in) or
//                       that the plugin rejects; also a host that cannot
//                       start, dies or does not answer while loading
//   faults during a run std::runtime_error naming the plugin and the call:
//                       it threw (its message), reported a failure, died
//                       (the signal or exit status), broke the protocol, or
//                       did not answer in time. On a timeout the host is
//                       sent SIGUSR1 and given 0.5 s to answer FAILED with
//                       where it was (the Python host does; the C host
//                       ignores the signal), then killed; the fault quotes
//                       that answer. The closed loop turns the fault into
//                       RunOutcome::kControllerFault.
//
// A non-finite command passes through unchanged: the closed loop refuses it.
// Every call costs a round trip between processes (bench/controller_bench.cc
// measures it against a call in process), which the 1 ms control tick
// affords. The host dies with the thread that started it (PR_SET_PDEATHSIG).

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "controllers/plugin_description.h"
#include "core/control_types.h"

namespace wiper::controllers {

struct PluginHostOptions {
  double call_timeout_s = 1.0;    // each reset, on_impact and on_tick
  double load_timeout_s = 10.0;   // describing and creating the controller
  // How messages name what runs in the host: "<kind> <file> died in on_tick:
  // ...", and refusals are ParameterError("controller.<kind>", <file>, ...).
  // An empty file: the host's last argument.
  std::string kind = "plugin";
  std::string file;
  void validate() const;          // both timeouts in (0, 3600] (ParameterError)
};

// The file descriptor of the socket in the host process: its argv says
// "--socket 3". Every other descriptor is closed by the exec, but for stdin
// (/dev/null) and stdout and stderr (the program's stderr, so that a plugin's
// prints neither vanish nor mix with the program's output).
inline constexpr int kPluginHostSocketFd = 3;

// Starts the host `argv` (argv[0] is the executable's path), waits for its
// description, refuses a plant it does not apply to, validates and completes
// the parameters (complete_plugin_parameters) and creates the controller.
std::unique_ptr<Controller> launch_plugin_host(std::vector<std::string> argv,
                                               const std::map<std::string, std::string>& parameters,
                                               const PluginHostOptions& options, PlantKind plant);

// Starts the host `argv`, returns its description and lets it go: what
// `wiper control list --plugin` and the scenario loader need to know.
PluginDescription describe_plugin_host(std::vector<std::string> argv, const PluginHostOptions& options);

// The C host: $WIPER_PLUGIN_HOST, else wiper-plugin-host next to this
// program's executable (the build tree), else ../libexec/wiper/ from it (an
// installed program). ParameterError saying where it looked when none runs.
std::string find_plugin_host_executable();

// The C host's argv for the library at `library_path`.
std::vector<std::string> c_plugin_host_argv(const std::string& library_path);

// The C host running the library at `library_path`.
std::unique_ptr<Controller> load_isolated_plugin_controller(const std::string& library_path,
                                                            const std::map<std::string, std::string>& parameters,
                                                            const PluginHostOptions& options, PlantKind plant);

}  // namespace wiper::controllers

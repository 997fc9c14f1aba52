#pragma once
// External controllers run in a child process (the plugin host), so that a
// plugin that crashes (SIGSEGV, abort) or blocks forever cannot take the
// program down with it. The child loads the plugin with
// load_plugin_controller (plugin_controller.h) and serves each call of the
// Controller interface over a socket; the parent waits for every answer at
// most `call_timeout_s`.
//
//   refusals at load    ParameterError, as in process: a library that does
//                       not load, another ABI, parameters the plugin rejects;
//                       also a plugin that dies or does not answer while it
//                       is created
//   faults during a run std::runtime_error naming the plugin and the call:
//                       it threw (its message), reported a failure, died
//                       (the signal or exit status), or did not answer in
//                       time (the child is then killed). The closed loop
//                       turns it into RunOutcome::kControllerFault.
//
// A non-finite command passes through unchanged: the closed loop refuses it.
// Every call costs a round trip between processes (about 40 us on the
// project's shared 2-core machine, against tens of nanoseconds in process:
// bench/controller_bench.cc), which the 1 ms control tick affords. The child
// is forked without exec: call this from a program that has no other threads
// running plugin code. It dies with the program that started it.

#include <map>
#include <memory>
#include <string>

#include "controllers/controller.h"

namespace wiper::controllers {

struct PluginHostOptions {
  double call_timeout_s = 1.0;    // each reset, on_impact and on_tick
  double load_timeout_s = 10.0;   // loading and creating the plugin
  void validate() const;          // both in (0, 3600] (ParameterError)
};

std::unique_ptr<Controller> load_isolated_plugin_controller(
    const std::string& library_path, const std::map<std::string, std::string>& parameters,
    const PluginHostOptions& options = {});

}  // namespace wiper::controllers

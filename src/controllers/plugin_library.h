#pragma once
// A controller plugin's shared library, loaded into this process: its table
// read and checked (ABI 1 or 2, wiper/controller_abi.h), its description
// (plugin_description.h) and instances created from it. Used in the program
// for isolation: in-process and in the C plugin host (src/plugin_host/) for
// the default isolation.
//
// Refusals are ParameterErrors naming controller.plugin and the library: a
// file that does not load (the loader's reason), no entry point, an unknown
// ABI version, a table with a missing function, a malformed parameter table
// (naming the entry), parameters the plugin rejects.

#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "controllers/controller.h"
#include "controllers/plugin_description.h"

namespace wiper::controllers {

// A plugin's call that failed (ABI 2: it returned nonzero; ABI 1: on_tick did):
// what() names the plugin and the call, reason() is the plugin's own words.
class PluginCallFailure : public std::runtime_error {
 public:
  PluginCallFailure(const std::string& what, std::string reason)
      : std::runtime_error(what), reason_(std::move(reason)) {}
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

class PluginLibrary : public std::enable_shared_from_this<PluginLibrary> {
 public:
  static std::shared_ptr<PluginLibrary> open(const std::string& path);
  ~PluginLibrary();
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;

  const std::string& path() const { return path_; }
  const PluginDescription& description() const { return description_; }

  // An instance, from parameters completed by complete_plugin_parameters
  // (ABI 2: checked again against the table; ABI 1: handed over as text).
  // The library stays loaded while the instance lives.
  std::unique_ptr<Controller> create(const std::map<std::string, std::string>& parameters);

  struct Table;  // the version's function table (plugin_library.cc)

 private:
  explicit PluginLibrary(std::string path) : path_(std::move(path)) {}
  std::string path_;
  void* handle_ = nullptr;
  const void* table_ = nullptr;
  PluginDescription description_;
};

}  // namespace wiper::controllers

#pragma once
// Plugins named by name instead of path: `controller: {plugin: NAME}` finds
// NAME.so, then libNAME.so, in each directory of WIPER_PLUGIN_PATH
// (colon-separated, searched in order). A name is letters, digits, '_' and
// '-' only; anything else (a '/', a '.') is a path.

#include <string>

namespace wiper::controllers {

bool is_plugin_name(const std::string& text);

// The first match's absolute path; a ParameterError (controller.plugin, the
// name) listing every file it looked for when none exists.
std::string find_plugin_by_name(const std::string& name);

}  // namespace wiper::controllers

#include "controllers/plugin_search.h"

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "core/parameter_error.h"

namespace wiper::controllers {

bool is_plugin_name(const std::string& text) {
  if (text.empty()) return false;
  for (const char c : text)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-'))
      return false;
  return true;
}

std::string find_plugin_by_name(const std::string& name) {
  namespace fs = std::filesystem;
  const char* variable = std::getenv("WIPER_PLUGIN_PATH");
  const std::string path = variable ? variable : "";
  std::vector<std::string> looked;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t colon = std::min(path.find(':', start), path.size());
    const std::string directory = path.substr(start, colon - start);
    start = colon + 1;
    if (directory.empty()) continue;
    for (const std::string& file : {name + ".so", "lib" + name + ".so"}) {
      const fs::path candidate = fs::absolute(fs::path(directory) / file).lexically_normal();
      std::error_code error;
      if (fs::is_regular_file(candidate, error)) return candidate.string();
      looked.push_back(candidate.string());
    }
  }
  std::string where;
  for (const std::string& file : looked) where += (where.empty() ? "" : ", ") + file;
  throw ParameterError("controller.plugin", name, "a plugin's path, or a name found in WIPER_PLUGIN_PATH",
                       looked.empty() ? "WIPER_PLUGIN_PATH is empty: no directory to look in for " + name + ".so"
                                      : "not found in WIPER_PLUGIN_PATH (looked for " + where + ")");
}

}  // namespace wiper::controllers

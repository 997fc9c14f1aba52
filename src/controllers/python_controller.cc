#include "controllers/python_controller.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "core/installed_files.h"
#include "core/parameter_error.h"

namespace wiper::controllers {

namespace {

namespace fs = std::filesystem;

constexpr const char* kDefaultPython = "/usr/bin/python3";

[[noreturn]] void refuse(const std::string& value, const std::string& allowed, const std::string& reason) {
  throw ParameterError("controller.python", value, allowed, reason);
}

bool holds_wiper_control(const fs::path& directory) {
  std::error_code error;
  return fs::is_regular_file(directory / "wiper_control" / "host.py", error);
}

// A Python string literal of `text`, for the bootstrap's command line.
std::string python_literal(const std::string& text) {
  std::string literal = "'";
  for (const char c : text) {
    if (c == '\\' || c == '\'') literal += '\\';
    if (c == '\n') {
      literal += "\\n";
      continue;
    }
    literal += c;
  }
  return literal + "'";
}

}  // namespace

std::string find_wiper_control_directory() {
  std::vector<fs::path> candidates;
  if (const fs::path self = executable_directory(); !self.empty())
    candidates.push_back((self / ".." / WIPER_INSTALL_PYTHONDIR).lexically_normal());
  candidates.emplace_back(WIPER_SOURCE_PYTHON_DIR);
  std::string looked;
  for (const fs::path& candidate : candidates) {
    if (holds_wiper_control(candidate)) return candidate.string();
    looked += (looked.empty() ? "" : ", ") + candidate.string();
  }
  refuse("wiper_control", "the wiper_control module installed with wiper",
         "not found (looked in " + looked + ")");
}

std::string find_python_interpreter() {
  const char* chosen = std::getenv("WIPER_PYTHON");
  const std::string python = chosen && *chosen ? chosen : kDefaultPython;
  if (::access(python.c_str(), X_OK) != 0)
    refuse(python, "a python3 interpreter ($WIPER_PYTHON, default " + std::string(kDefaultPython) + ")",
           "it is not an executable file");
  return python;
}

std::vector<std::string> python_host_argv(const std::string& file, const std::string& class_name) {
  const std::string bootstrap = "import sys; sys.path.insert(0, " + python_literal(find_wiper_control_directory()) +
                                "); from wiper_control.host import main; sys.exit(main())";
  std::vector<std::string> argv = {find_python_interpreter(), "-I", "-B", "-c", bootstrap,
                                   "--socket", std::to_string(kPluginHostSocketFd), "--file", file};
  if (!class_name.empty()) {
    argv.emplace_back("--class");
    argv.push_back(class_name);
  }
  return argv;
}

PluginHostOptions python_host_options(const std::string& file, PluginHostOptions options) {
  options.kind = "python";
  options.file = file;
  return options;
}

std::unique_ptr<Controller> load_python_controller(const std::string& file, const std::string& class_name,
                                                   const std::map<std::string, std::string>& parameters,
                                                   const PluginHostOptions& options, PlantKind plant) {
  return launch_plugin_host(python_host_argv(file, class_name), parameters, python_host_options(file, options),
                            plant);
}

PluginDescription describe_python_controller(const std::string& file, const std::string& class_name,
                                             const PluginHostOptions& options) {
  return describe_plugin_host(python_host_argv(file, class_name), python_host_options(file, options));
}

}  // namespace wiper::controllers

#pragma once
// Shared by the tests of the installed tree and of the Debian package: running
// commands from a directory outside the source tree, and listing files.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "../cli/run_wiper.h"

namespace wiper::test {

// A fresh directory, made the current one, with no WIPER_MODELS_DIR: what the
// program finds from there, it finds from its own prefix.
inline std::filesystem::path outside_directory(const std::string& name) {
  const std::filesystem::path dir = fresh_directory("installed-" + name);
  std::filesystem::create_directories(dir);
  std::filesystem::current_path(dir);
  ::unsetenv("WIPER_MODELS_DIR");
  return dir;
}

// `command` through the shell from the current directory, its stdout and
// stderr captured.
inline CommandResult shell(const std::string& command) {
  const std::filesystem::path err = std::filesystem::current_path() / "stderr.txt";
  CommandResult result;
  std::FILE* pipe = ::popen((command + " 2>" + err.string()).c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  size_t count;
  while ((count = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.out.append(buffer, count);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.err = read_text(err);
  return result;
}

inline CommandResult run(const std::filesystem::path& program, const std::string& arguments) {
  return shell(program.string() + " " + arguments);
}

// The names of the files directly in `dir` whose extension is in `extensions`.
inline std::set<std::string> files_in(const std::filesystem::path& dir, const std::set<std::string>& extensions) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.is_regular_file() && extensions.count(entry.path().extension().string()))
      names.insert(entry.path().filename().string());
  return names;
}

// A short run of Chapter 6's orbit on the exact planar model into run/ (its
// recording kept for the renderer), from the current directory.
inline CommandResult short_run(const std::filesystem::path& program) {
  std::ofstream("scenario.yaml")
      << "name: installed-render\n"
      << "plant: {kind: wiper, backend: exact-planar, theta_deg: 40, pivot_separation_m: 0}\n"
      << "controller: {name: sinusoidal, parameters: {amplitude_deg: 12, omega_radps: 4.0734, m: 1}}\n"
      << "initial: {throw: {position_m: [0.05, 0.45]}}\n"
      << "stop: {duration_s: 0.2}\n"
      << "output: {write: [summary, trajectory]}\n";
  return run(program, "run scenario.yaml --out run --no-report");
}

}  // namespace wiper::test

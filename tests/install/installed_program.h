#pragma once
// Shared by the tests of the installed tree and of the Debian package: running
// commands from a directory outside the source tree, and listing files.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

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

// The directories of the plugins (shared libraries) a build holds, joined
// with ':' (a WIPER_PLUGIN_PATH).
inline std::string plugin_path(const std::filesystem::path& build) {
  std::set<std::string> dirs;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(build))
    if (entry.is_regular_file() && entry.path().extension() == ".so" &&
        entry.path().string().find("CMakeFiles") == std::string::npos)
      dirs.insert(entry.path().parent_path().string());
  std::string path;
  for (const auto& dir : dirs) path += (path.empty() ? "" : ":") + dir;
  return path;
}

// Runs each scenario of `examples` (the folder copied whole into the current
// directory, so that a scenario's Python controller beside it comes along) on
// `program` with the plugins of `build` found by name, and expects each to run
// to its stop with its controller juggling: exit 0, no fault, no lost object.
inline void expect_examples_run(const std::filesystem::path& program, const std::filesystem::path& examples,
                                const std::filesystem::path& build) {
  namespace fs = std::filesystem;
  const std::string path = plugin_path(build);
  ASSERT_FALSE(path.empty()) << "examples/ built no plugin in " << build;
  const fs::path copy = fs::absolute("examples");
  fs::remove_all(copy);
  fs::copy(examples, copy, fs::copy_options::recursive);
  std::vector<fs::path> scenarios;
  for (const auto& entry : fs::recursive_directory_iterator(copy))
    if (entry.path().extension() == ".yaml") scenarios.push_back(entry.path());
  ASSERT_FALSE(scenarios.empty()) << "examples/ holds no scenario (*.yaml)";
  ::setenv("WIPER_PLUGIN_PATH", path.c_str(), 1);
  for (const fs::path& scenario : scenarios) {
    const std::string out = scenario.stem().string() + "-out";
    const CommandResult result = run(program, "run " + scenario.string() + " --out " + out + " --no-report");
    EXPECT_EQ(result.exit_code, 0) << scenario << "\n" << result.out << result.err;
    const auto summary = nlohmann::json::parse(read_text(fs::path(out) / "summary.json"), nullptr, false);
    ASSERT_TRUE(summary.is_object()) << scenario;
    const std::string outcome = summary.value("outcome", "");
    EXPECT_TRUE(outcome == "completed" || outcome == "stabilised") << scenario << ": " << outcome;
    EXPECT_GT(summary.value("true_impacts", 0), 0) << scenario;
  }
  ::unsetenv("WIPER_PLUGIN_PATH");
}

}  // namespace wiper::test

// The installed tree (cmake --install into a fresh prefix, ctest fixture
// install.into_prefix): what it holds, the installed program run from a
// directory outside the source tree (so its meshes can only come from the
// prefix), and projects built against the prefix alone with
// find_package(wiper) (fixtures install.build_consumer, install.build_examples).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "installed_program.h"

namespace wiper::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kPrefix = WIPER_INSTALL_PREFIX;
const fs::path kSource = WIPER_SOURCE_DIR;

// The installed program (WIPER_EXECUTABLE is P/bin/wiper here).
CommandResult run_installed(const std::string& arguments) { return run_wiper(arguments); }

TEST(InstalledTree, HoldsTheProgramTheMeshesAndTheDocumentation) {
  EXPECT_TRUE(fs::is_regular_file(kPrefix / "bin" / "wiper"));
  const auto meshes = files_in(kSource / "models", {".obj"});
  ASSERT_FALSE(meshes.empty());
  EXPECT_EQ(files_in(kPrefix / "share" / "wiper" / "models", {".obj"}), meshes);
  const fs::path doc = kPrefix / "share" / "doc" / "wiper";
  EXPECT_EQ(read_text(doc / "README.md"), read_text(kSource / "README.md"));
  const auto pages = files_in(kSource / "docs", {".md", ".png", ".svg"});
  ASSERT_FALSE(pages.empty());
  EXPECT_EQ(files_in(doc / "docs", {".md", ".png", ".svg"}), pages);
  EXPECT_EQ(files_in(doc / "docs" / "reproductions", {".png"}), files_in(kSource / "docs" / "reproductions", {".png"}));
  EXPECT_EQ(files_in(kPrefix / "share" / "wiper" / "scenarios", {".yaml"}), files_in(kSource / "scenarios", {".yaml"}));
}

TEST(InstalledTree, HoldsThePackageConfigAndTheAnalyticLibrary) {
  const fs::path cmake = kPrefix / "lib" / "cmake" / "wiper";
  for (const char* file : {"wiperConfig.cmake", "wiperConfigVersion.cmake", "wiperTargets.cmake"})
    EXPECT_TRUE(fs::is_regular_file(cmake / file)) << file;
  const std::string targets = read_text(cmake / "wiperTargets.cmake");
  for (const char* target : {"wiper::analytic", "wiper::core", "wiper::plant"})
    EXPECT_NE(targets.find(target), std::string::npos) << target;
  // Every header of the libraries it links, in the folders the sources name.
  for (const char* folder : {"analytic", "core", "plant"}) {
    const auto headers = files_in(kSource / "src" / folder, {".h"});
    ASSERT_FALSE(headers.empty()) << folder;
    for (const auto& header : headers)
      EXPECT_TRUE(fs::is_regular_file(kPrefix / "include" / "wiper" / folder / header)) << folder << "/" << header;
  }
  EXPECT_TRUE(fs::is_regular_file(kPrefix / "include" / "wiper" / "core" / "version.h"));
  // Static: nothing to find at run time.
  EXPECT_TRUE(fs::is_regular_file(kPrefix / "lib" / "libwiper_analytic.a"));
  EXPECT_TRUE(fs::is_regular_file(kPrefix / "lib" / "libwiper_core.a"));
}

void write_short_run(const fs::path& dir) {
  const CommandResult result = short_run(kPrefix / "bin" / "wiper");
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  ASSERT_TRUE(fs::is_regular_file(dir / "run" / "recording.json"));
}

TEST(InstalledProgram, RendersWithTheMeshesOfItsPrefix) {
  const fs::path dir = outside_directory("render");
  write_short_run(dir);
  const CommandResult result = run_installed("render run --size 64x36 --fps 10 --frames frames --quiet");
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
  EXPECT_TRUE(fs::is_regular_file(dir / "frames" / "frame_000000.png")) << result.out;
}

// A copy of the program in another prefix reads that prefix's meshes, not the
// ones it was installed with nor the source tree's: a broken table.obj there
// is the error, by its path. WIPER_MODELS_DIR still overrides.
TEST(InstalledProgram, FindsTheMeshesRelativeToItself) {
  const fs::path dir = outside_directory("relocated");
  write_short_run(dir);
  const fs::path moved = dir / "moved";
  fs::create_directories(moved / "bin");
  fs::create_directories(moved / "share" / "wiper" / "models");
  fs::copy_file(kPrefix / "bin" / "wiper", moved / "bin" / "wiper");
  std::ofstream(moved / "share" / "wiper" / "models" / "table.obj") << "not a mesh\n";
  const CommandResult broken = run(moved / "bin" / "wiper", "render run --size 64x36 --fps 10 --frames frames --quiet");
  EXPECT_NE(broken.exit_code, 0);
  const std::string expected = "cannot load the model " + (moved / "share" / "wiper" / "models" / "table.obj").string();
  EXPECT_NE(broken.err.find(expected), std::string::npos) << broken.err;

  ::setenv("WIPER_MODELS_DIR", (kPrefix / "share" / "wiper" / "models").c_str(), 1);
  const CommandResult overridden = run(moved / "bin" / "wiper", "render run --size 64x36 --fps 10 --frames frames --quiet");
  ::unsetenv("WIPER_MODELS_DIR");
  EXPECT_EQ(overridden.exit_code, 0) << overridden.err;
  EXPECT_TRUE(fs::is_regular_file(dir / "frames" / "frame_000000.png"));
}

// The CMake cache of a project built against the prefix.
std::string cached(const fs::path& build, const std::string& variable) {
  std::istringstream cache(read_text(build / "CMakeCache.txt"));
  std::string line;
  while (std::getline(cache, line))
    if (line.rfind(variable + ":", 0) == 0) return line.substr(line.find('=') + 1);
  return "";
}

TEST(PackageConsumer, FoundThePackageInThePrefix) {
  EXPECT_EQ(fs::path(cached(WIPER_CONSUMER_BUILD, "wiper_DIR")), kPrefix / "lib" / "cmake" / "wiper");
}

// wiper::analytic linked from outside gives the program's numbers, to the bit.
TEST(PackageConsumer, AnalyticLibraryGivesTheProgramsNumbers) {
  outside_directory("analytic");
  const CommandResult probe = run(fs::path(WIPER_CONSUMER_BUILD) / "analytic_probe", "40 0.5 2.5 12 4.0734");
  ASSERT_EQ(probe.exit_code, 0) << probe.err;
  std::istringstream lines(probe.out);
  std::string name, value;
  double flight_s = 0, radius = 0;
  while (lines >> name >> value) (name == "flight_right_s" ? flight_s : radius) = std::strtod(value.c_str(), nullptr);

  const CommandResult program = run_installed(
      "analytic fixed-point --model rotational --theta-deg 40 --e 0.5 --g 2.5 --amplitude-deg 12 --omega 4.0734 --json");
  ASSERT_EQ(program.exit_code, 0) << program.err;
  const json report = json::parse(program.out);
  double program_flight_s = -1;
  for (const json& quantity : report["quantities"])
    if (quantity["name"] == "flight right -> left") program_flight_s = quantity["value"].get<double>();
  EXPECT_GT(flight_s, 0);
  EXPECT_EQ(flight_s, program_flight_s);
  EXPECT_GT(radius, 0);
  EXPECT_EQ(radius, report["spectral_radius"].get<double>());
}

// examples/ built against the prefix: each of its scenarios, copied out of the
// source tree, runs on the installed program with the plugins it built, found
// by name through WIPER_PLUGIN_PATH (the plugin host from the prefix's
// libexec/wiper), to its stop.
TEST(InstalledExamples, ScenariosRunWithThePluginsBuiltAgainstThePrefix) {
  const fs::path examples = WIPER_EXAMPLES_SOURCE;
  EXPECT_TRUE(fs::is_regular_file(kPrefix / "libexec" / "wiper" / "wiper-plugin-host"));
  EXPECT_TRUE(fs::is_regular_file(kPrefix / "include" / "wiper" / "controller_abi.h"));
  outside_directory("examples");
  expect_examples_run(kPrefix / "bin" / "wiper", examples, WIPER_EXAMPLES_BUILD);
}

}  // namespace
}  // namespace wiper::test

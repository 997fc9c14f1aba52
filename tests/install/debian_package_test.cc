// The Debian package (`cpack -G DEB`, ctest fixture install.debian_package;
// label long): its control fields, that it holds exactly the installed tree
// under /usr, that apt resolves it on a fresh Debian system of this release,
// and that dpkg installs it into a throwaway root, where its program runs and
// renders with the meshes installed there, a project and the example plugins
// (examples/, when the tree has it) build against its CMake package and run,
// and that dpkg removes it without a trace.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "installed_program.h"

namespace wiper::test {
namespace {

namespace fs = std::filesystem;

const fs::path kPrefix = WIPER_INSTALL_PREFIX;

fs::path package_file() {
  for (const auto& entry : fs::directory_iterator(WIPER_PACKAGE_DIR))
    if (entry.path().extension() == ".deb") return entry.path();
  return {};
}

std::string field(const std::string& name) {
  const CommandResult result = shell("dpkg-deb --field " + package_file().string() + " " + name);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  return result.out.substr(0, result.out.find_last_not_of('\n') + 1);
}

TEST(DebianPackage, IsNamedVersionedAndDeclaresItsRuntimeDependencies) {
  outside_directory("package-fields");
  ASSERT_FALSE(package_file().empty()) << "no .deb in " << WIPER_PACKAGE_DIR;
  EXPECT_EQ(field("Package"), "wiper");
  EXPECT_EQ(field("Version"), WIPER_VERSION);
  EXPECT_EQ(field("Architecture") + "\n", shell("dpkg --print-architecture").out);
  EXPECT_NE(field("Maintainer").find('@'), std::string::npos);
  EXPECT_FALSE(field("Description").empty());
  // The libraries the program links (dpkg-shlibdeps) and the programs it starts.
  const std::string depends = field("Depends");
  for (const char* package : {"libbullet", "libassimp", "libosmesa6", "libpng16", "libstdc++6", "ffmpeg",
                              "python3", "python3-numpy", "gnuplot"})
    EXPECT_NE(depends.find(package), std::string::npos) << package << " not in " << depends;
}

// Every file `cmake --install` puts in a prefix, and nothing else, under usr/.
TEST(DebianPackage, HoldsTheInstalledTreeUnderUsr) {
  outside_directory("package-contents");
  std::set<std::string> installed, packaged;
  for (const auto& entry : fs::recursive_directory_iterator(kPrefix))
    if (!entry.is_directory()) installed.insert("./usr/" + fs::relative(entry.path(), kPrefix).string());
  const CommandResult contents = shell("dpkg-deb --contents " + package_file().string());
  ASSERT_EQ(contents.exit_code, 0) << contents.err;
  std::istringstream lines(contents.out);
  std::string line;
  while (std::getline(lines, line))
    if (line.back() != '/') packaged.insert(line.substr(line.rfind(' ') + 1));
  EXPECT_TRUE(installed.count("./usr/bin/wiper"));
  EXPECT_TRUE(installed.count("./usr/share/wiper/models/table.obj"));
  EXPECT_TRUE(installed.count("./usr/lib/cmake/wiper/wiperConfig.cmake"));
  EXPECT_EQ(packaged, installed);
}

// A fresh system of this release: the dpkg status of a minimal installation
// (tests/install/fresh_debian_status.py), every other package from the
// archive's lists (apt-get update), nothing downloaded.
TEST(DebianPackage, ResolvesOnAFreshDebianSystem) {
  const fs::path dir = outside_directory("package-apt");
  const CommandResult status =
      shell(std::string(WIPER_PYTHON) + " " + WIPER_SOURCE_DIR + "/tests/install/fresh_debian_status.py fresh-status");
  ASSERT_EQ(status.exit_code, 0) << status.err;
  const CommandResult apt = shell("apt-get install --simulate -o Debug::NoLocking=1 -o Dir::State::status=" +
                                  (dir / "fresh-status").string() + " " + package_file().string());
  EXPECT_EQ(apt.exit_code, 0) << apt.out << apt.err;
  EXPECT_NE(apt.out.find("Inst wiper (" WIPER_VERSION), std::string::npos) << apt.out;
  for (const char* package : {"Inst ffmpeg ", "Inst python3 ", "Inst libosmesa6 ", "Inst libassimp5 "})
    EXPECT_NE(apt.out.find(package), std::string::npos) << package << " is not installed with wiper:\n" << apt.out;
}

// dpkg --root: a real install (unpack, configure, the root's own database)
// into a directory whose dpkg database is this machine's, so that the
// dependencies count as installed (they are: the program runs with them).
TEST(DebianPackage, InstallsRunsAndRemovesInAThrowawayRoot) {
  const fs::path dir = outside_directory("package-root");
  const fs::path root = dir / "root";
  fs::create_directories(root / "var" / "lib" / "dpkg" / "info");
  fs::create_directories(root / "var" / "lib" / "dpkg" / "updates");
  fs::copy_file("/var/lib/dpkg/status", root / "var" / "lib" / "dpkg" / "status");
  const std::string dpkg = "dpkg --root=" + root.string() + " --log=/dev/null --force-not-root ";
  const CommandResult install = shell(dpkg + "-i " + package_file().string());
  ASSERT_EQ(install.exit_code, 0) << install.out << install.err;
  EXPECT_NE(install.out.find("Setting up wiper (" WIPER_VERSION ")"), std::string::npos) << install.out;
  EXPECT_NE(shell(dpkg + "-s wiper").out.find("Status: install ok installed"), std::string::npos);

  const fs::path program = root / "usr" / "bin" / "wiper";
  const CommandResult version = run(program, "--version");
  EXPECT_EQ(version.exit_code, 0) << version.err;
  EXPECT_NE(version.out.find(WIPER_VERSION), std::string::npos) << version.out;
  const CommandResult simulated = short_run(program);
  ASSERT_EQ(simulated.exit_code, 0) << simulated.out << simulated.err;
  const CommandResult rendered = run(program, "render run --size 64x36 --fps 10 --frames frames --quiet");
  EXPECT_EQ(rendered.exit_code, 0) << rendered.err;
  EXPECT_TRUE(fs::is_regular_file(dir / "frames" / "frame_000000.png"));
  // Those meshes were the root's: without its table.obj the render names it.
  const fs::path table = root / "usr" / "share" / "wiper" / "models" / "table.obj";
  fs::rename(table, dir / "table.obj");
  const CommandResult missing = run(program, "render run --size 64x36 --fps 10 --frames frames --quiet");
  fs::rename(dir / "table.obj", table);
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.err.find("cannot load the model " + table.string()), std::string::npos) << missing.err;

  // A project built against the package's CMake config, where dpkg put it.
  const CommandResult consumer =
      shell("cmake -DSOURCE=" WIPER_CONSUMER_SOURCE " -DBINARY=" WIPER_PACKAGE_CONSUMER_BUILD " -DPREFIX=" +
            (root / "usr").string() + " -DCOMPILER=" WIPER_CONSUMER_COMPILER " -DLAUNCHER=" WIPER_CONSUMER_LAUNCHER
            " -P " WIPER_SOURCE_DIR "/tests/install/build_against_prefix.cmake");
  ASSERT_EQ(consumer.exit_code, 0) << consumer.out << consumer.err;
  const CommandResult probe = run(fs::path(WIPER_PACKAGE_CONSUMER_BUILD) / "analytic_probe", "40 0.5 2.5 12 4.0734");
  EXPECT_EQ(probe.exit_code, 0) << probe.err;
  const CommandResult program_report = run(program,
      "analytic fixed-point --model rotational --theta-deg 40 --e 0.5 --g 2.5 --amplitude-deg 12 --omega 4.0734 --json");
  ASSERT_EQ(program_report.exit_code, 0) << program_report.err;
  const double radius = nlohmann::json::parse(program_report.out)["spectral_radius"].get<double>();
  const auto at = probe.out.find("spectral_radius ");
  ASSERT_NE(at, std::string::npos) << probe.out;
  EXPECT_EQ(std::strtod(probe.out.c_str() + at + 16, nullptr), radius);

  // The example plugins, built against the package's SDK, run by its program
  // through its plugin host.
  const fs::path examples = WIPER_EXAMPLES_SOURCE;
  const CommandResult built =
      shell("cmake -DSOURCE=" + examples.string() + " -DBINARY=" WIPER_PACKAGE_EXAMPLES_BUILD " -DPREFIX=" +
            (root / "usr").string() + " -DCOMPILER=" WIPER_CONSUMER_COMPILER " -DLAUNCHER=" WIPER_CONSUMER_LAUNCHER
            " -P " WIPER_SOURCE_DIR "/tests/install/build_against_prefix.cmake");
  ASSERT_EQ(built.exit_code, 0) << built.out << built.err;
  expect_examples_run(program, examples, WIPER_PACKAGE_EXAMPLES_BUILD);

  const CommandResult remove = shell(dpkg + "-r wiper");
  EXPECT_EQ(remove.exit_code, 0) << remove.out << remove.err;
  EXPECT_FALSE(fs::exists(program));
  EXPECT_FALSE(fs::exists(root / "usr" / "share" / "wiper"));
  EXPECT_FALSE(fs::exists(root / "usr" / "lib" / "cmake" / "wiper"));
}

}  // namespace
}  // namespace wiper::test

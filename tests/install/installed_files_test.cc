// core/installed_files.h: the running program's own directory, and the
// installed folders found relative to it (what an installed wiper uses to find
// its meshes wherever its prefix is).

#include "core/installed_files.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace wiper {
namespace {

namespace fs = std::filesystem;

TEST(InstalledFiles, TheExecutableDirectoryHoldsThisTestProgram) {
  const fs::path dir = executable_directory();
  ASSERT_FALSE(dir.empty());
  EXPECT_TRUE(dir.is_absolute());
  EXPECT_TRUE(fs::is_regular_file(dir / "install_installed_files_test"));
}

TEST(InstalledFiles, AnExistingRelativeFolderIsFoundNormalised) {
  const fs::path dir = executable_directory();
  const auto parent = installed_directory("..");
  ASSERT_TRUE(parent.has_value());
  EXPECT_EQ(*parent, dir.parent_path());
  const auto same = installed_directory("../" + dir.filename().string() + "/./");
  ASSERT_TRUE(same.has_value());
  EXPECT_EQ(*same, dir);
}

TEST(InstalledFiles, AMissingFolderOrAFileIsNotFound) {
  EXPECT_FALSE(installed_directory("../share/no-such-folder-of-wiper").has_value());
  EXPECT_FALSE(installed_directory("install_installed_files_test").has_value());  // a file, not a folder
}

}  // namespace
}  // namespace wiper

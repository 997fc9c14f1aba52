#include "core/installed_files.h"

#include <system_error>

namespace wiper {

std::filesystem::path executable_directory() {
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  return executable.parent_path();
}

std::optional<std::filesystem::path> installed_directory(const std::filesystem::path& relative) {
  const std::filesystem::path directory = executable_directory();
  if (directory.empty()) return std::nullopt;
  std::filesystem::path candidate = (directory / relative).lexically_normal();
  // "a/b/.." normalises to "a/"; the folder is "a".
  if (candidate.has_relative_path() && !candidate.has_filename()) candidate = candidate.parent_path();
  std::error_code error;
  if (!std::filesystem::is_directory(candidate, error)) return std::nullopt;
  return candidate;
}

}  // namespace wiper

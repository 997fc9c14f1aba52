#pragma once
// Where an installed wiper finds the files it ships with (meshes, helper
// programs): relative to its own executable, so that an installed tree works
// wherever it is put (a prefix, a package's /usr, a copy of either).

#include <filesystem>
#include <optional>

namespace wiper {

// The directory of the running executable (/proc/self/exe, symbolic links
// resolved); empty when the system does not tell.
std::filesystem::path executable_directory();

// executable_directory() / relative, normalised (no trailing separator), when that is an existing
// directory: the installed counterpart of a source-tree folder, e.g.
// "../share/wiper/models" from bin/. Empty otherwise (in the build tree).
std::optional<std::filesystem::path> installed_directory(const std::filesystem::path& relative);

}  // namespace wiper

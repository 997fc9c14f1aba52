#pragma once
// Files appear under their final name only when complete: content is written to
// a temporary file beside the target, flushed, then renamed over it. A failure
// (unwritable directory, full disk) throws OutputError naming the path, and
// leaves no half-written file under the final name.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace wiper::report {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// Creates `directory` (and parents) or throws OutputError saying why.
void ensure_directory(const std::filesystem::path& directory);

}  // namespace wiper::report

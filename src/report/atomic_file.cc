#include "report/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

namespace wiper::report {

namespace {
[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what, int error) {
  throw OutputError("cannot write " + path.string() + ": " + what + ": " + std::strerror(error));
}
}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  // Unique per process, so that two writers of the same file (concurrent
  // shard merges) never share a temporary; the last rename wins, whole.
  const std::filesystem::path temporary = path.string() + ".partial." + std::to_string(getpid());
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (!file) fail(path, "open", errno);
  bool written = std::fwrite(content.data(), 1, content.size(), file) == content.size();
  // On the disk before the rename: a crash after it leaves the whole file.
  written = written && std::fflush(file) == 0 && fsync(fileno(file)) == 0;
  const int write_error = errno;
  const bool closed = std::fclose(file) == 0;  // a full disk may only show here
  if (!written || !closed) {
    const int error = written ? errno : write_error;
    std::remove(temporary.c_str());
    fail(path, "write", error);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(temporary.c_str());
    fail(path, "rename", error);
  }
}

void ensure_directory(const std::filesystem::path& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) throw OutputError("cannot create directory " + directory.string() + ": " + error.message());
}

}  // namespace wiper::report

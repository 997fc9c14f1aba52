#pragma once
// Inline scenario and sweep files for the sweep tests, written to a fresh
// temporary directory per test.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace wiper::sweep::test {

// Chapter 6's open-loop period-one orbit on the rotational map B~: cheap
// (a few milliseconds per run of 20 impacts).
inline const char* kMapBase = R"(name: base-orbit
plant:
  kind: wiper
  backend: map
  theta_deg: 40
  restitution: 0.5
controller:
  name: sinusoidal
  parameters: {amplitude_deg: 12, omega_radps: 4.0734, m: 1}
initial:
  orbit: {n: 1, m: 1, perturbation: 0.02}
stop:
  impacts: 20
)";

class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    path_ = std::filesystem::temp_directory_path() /
            ("wiper-sweep-" + tag + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto file = path_ / name;
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }

 private:
  std::filesystem::path path_;
};

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

}  // namespace wiper::sweep::test

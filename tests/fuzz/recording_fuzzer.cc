// Fuzzes the recording reader (render/read_recording.h) on a whole run
// directory. The input holds the directory's files one after another,
// separated by lines "====": recording.json, trajectory.csv, then optionally
// impacts.csv and reference.csv; a part that is absent is a file that does
// not exist. The files go to one fresh directory per fuzzing process.
//
// Promises checked, beyond not crashing, leaking or hanging:
//   - every refusal is a RecordingError (a ParameterError);
//   - an accepted recording has as many frames as recording.json says (at
//     least one), numbered 0, 1, 2, ..., at finite times that never
//     decrease, and true impacts numbered 1, 2, 3, ... in time order.

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/parameter_error.h"
#include "fuzz_support.h"
#include "render/read_recording.h"

namespace {

using namespace wiper;
namespace fs = std::filesystem;

const char* const kFiles[] = {"recording.json", "trajectory.csv", "impacts.csv", "reference.csv"};

// Made on first use, removed when the fuzzing process exits.
struct RunDirectory {
  fs::path path = fs::temp_directory_path() / ("wiper-fuzz-recording-" + std::to_string(::getpid()));
  RunDirectory() { fs::create_directories(path); }
  ~RunDirectory() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

const fs::path& run_directory() {
  static const RunDirectory directory;
  return directory.path;
}

std::vector<std::string> split_parts(const std::string& text) {
  std::vector<std::string> parts(1);
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    if (line == "====" && parts.size() < 4) {
      parts.emplace_back();
    } else {
      parts.back().append(line);
      if (end < text.size()) parts.back().push_back('\n');
    }
    start = end + 1;
  }
  return parts;
}

void write_directory(const std::vector<std::string>& parts) {
  for (size_t i = 0; i < 4; ++i) {
    const fs::path file = run_directory() / kFiles[i];
    if (i < parts.size()) {
      std::ofstream(file, std::ios::binary | std::ios::trunc) << parts[i];
    } else {
      std::error_code ignored;
      fs::remove(file, ignored);
    }
  }
}

void check(const render::Recording& recording) {
  const auto& frames = recording.frames;
  if (frames.empty() || static_cast<int>(frames.size()) != recording.meta.frames)
    fuzz::broken("as many frames as recording.json says", std::to_string(frames.size()));
  for (size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].index != static_cast<int>(i)) fuzz::broken("frames numbered 0, 1, 2, ...", std::to_string(i));
    if (!std::isfinite(frames[i].t_s) || (i > 0 && frames[i].t_s < frames[i - 1].t_s))
      fuzz::broken("finite frame times that never decrease", std::to_string(i));
  }
  const auto& impacts = recording.impacts;
  for (size_t i = 0; i < impacts.size(); ++i)
    if (impacts[i].k != static_cast<int>(i) + 1 || (i > 0 && impacts[i].t_s < impacts[i - 1].t_s))
      fuzz::broken("true impacts numbered 1, 2, 3, ... in time order", std::to_string(i));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  write_directory(split_parts(fuzz::as_text(data, size)));
  render::Recording recording;
  try {
    recording = render::read_recording(run_directory());
  } catch (const ParameterError&) {
    return 0;
  }
  check(recording);
  return 0;
}

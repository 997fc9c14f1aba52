// A controller that looks for what it must not see: at its first reset it
// searches its own process (the environment, /proc/self/cmdline, and every
// readable mapping of /proc/self/maps, read through /proc/self/mem) for two
// markers that tests/cli/sealed_barrier_test.cc writes into a scenario file:
// one in the scenario's description, one in the digits of the plant's true
// restitution. It prints what it found on stderr, one line:
//
//   barrier-probe: description <n> restitution <m> (<k> mappings, <b> bytes read) fds: 0 1 2 3
//
// ending with the file descriptors open in its process.
// The markers are kept here XOR-ed with a key, and compared byte by byte
// through the key, so that the probe's own memory never holds them in clear.
// It holds the arms at rest.

#include <dirent.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "wiper/controller.hpp"

extern char** environ;

namespace {

constexpr unsigned char kKey = 0x5a;

// A marker, XOR-ed with kKey at compile time: only the encoded bytes are in
// the library.
template <std::size_t N>
struct Hidden {
  std::array<unsigned char, N - 1> bytes{};
  constexpr explicit Hidden(const char (&text)[N]) {
    for (std::size_t i = 0; i + 1 < N; ++i) bytes[i] = static_cast<unsigned char>(text[i] ^ kKey);
  }
};

// What tests/cli/sealed_barrier_test.cc writes: in the description, and as
// the digits of the true restitution after "0.".
constexpr Hidden kDescription("SEALED-BARRIER-MARKER-description-q7v");
constexpr Hidden kRestitution("7000000000000000000001234567");

struct Marker {
  const unsigned char* bytes;
  std::size_t size;
};

// Counts the occurrences of `marker` that start in [data, data + starts),
// reading up to data + size.
long count_in(const unsigned char* data, std::size_t starts, std::size_t size, const Marker& marker) {
  const unsigned char first = static_cast<unsigned char>(marker.bytes[0] ^ kKey);
  long found = 0;
  for (std::size_t at = 0; at < starts;) {
    const void* hit = std::memchr(data + at, first, starts - at);
    if (!hit) break;
    at = static_cast<std::size_t>(static_cast<const unsigned char*>(hit) - data);
    if (at + marker.size <= size) {
      std::size_t i = 1;
      while (i < marker.size && static_cast<unsigned char>(data[at + i] ^ kKey) == marker.bytes[i]) ++i;
      if (i == marker.size) ++found;
    }
    ++at;
  }
  return found;
}

struct Tally {
  long description = 0, restitution = 0, mappings = 0;
  unsigned long long bytes = 0;
};

class Probe {
 public:
  Tally run() {
    for (char** variable = environ; variable && *variable; ++variable) search_all(*variable, std::strlen(*variable));
    std::ifstream cmdline("/proc/self/cmdline", std::ios::binary);
    const std::string arguments((std::istreambuf_iterator<char>(cmdline)), std::istreambuf_iterator<char>());
    search_all(arguments.data(), arguments.size());
    search_memory();
    return tally_;
  }

 private:
  const Marker description_{kDescription.bytes.data(), kDescription.bytes.size()};
  const Marker restitution_{kRestitution.bytes.data(), kRestitution.bytes.size()};
  Tally tally_;

  void search(const unsigned char* data, std::size_t starts, std::size_t size) {
    tally_.description += count_in(data, starts, size, description_);
    tally_.restitution += count_in(data, starts, size, restitution_);
  }
  void search_all(const char* text, std::size_t size) {
    search(reinterpret_cast<const unsigned char*>(text), size, size);
  }

  void search_memory() {
    std::ifstream maps("/proc/self/maps");
    const int memory = ::open("/proc/self/mem", O_RDONLY | O_CLOEXEC);
    if (memory < 0) return;
    // Each read runs a marker's length into the next chunk, so that a marker
    // across a boundary is seen, and counted once (where it starts).
    constexpr std::size_t kChunk = 1 << 20, kOverlap = 64;
    std::vector<unsigned char> buffer(kChunk + kOverlap);
    std::string line;
    while (std::getline(maps, line)) {
      unsigned long long from = 0, to = 0;
      char permissions[8] = {0};
      if (std::sscanf(line.c_str(), "%llx-%llx %7s", &from, &to, permissions) != 3 || permissions[0] != 'r') continue;
      // The sanitizers' shadow memory: terabytes of zeros, not the program's data.
      if (to - from > (1ull << 32)) continue;
      ++tally_.mappings;
      for (unsigned long long at = from; at < to; at += kChunk) {
        const auto want = static_cast<std::size_t>(std::min<unsigned long long>(kChunk + kOverlap, to - at));
        const ssize_t got = ::pread(memory, buffer.data(), want, static_cast<off_t>(at));
        if (got <= 0) break;  // unreadable ([vvar], a file mapped past its end): skipped
        const auto size = static_cast<std::size_t>(got);
        const std::size_t starts = std::min(size, kChunk);
        tally_.bytes += starts;
        search(buffer.data(), starts, size);
      }
    }
    ::close(memory);
  }
};

// The open descriptors, but for the one that lists them.
std::string open_descriptors() {
  std::string list;
  DIR* directory = ::opendir("/proc/self/fd");
  if (!directory) return "?";
  const int own = ::dirfd(directory);
  std::vector<int> fds;
  while (const dirent* entry = ::readdir(directory))
    if (entry->d_name[0] != '.' && std::atoi(entry->d_name) != own) fds.push_back(std::atoi(entry->d_name));
  ::closedir(directory);
  std::sort(fds.begin(), fds.end());
  for (int fd : fds) {
    if (!list.empty()) list.append(" ");
    list.append(std::to_string(fd));  // append: g++ 12 warns falsely (-Wrestrict) on operator+
  }
  return list;
}

}  // namespace

class BarrierProbe {
 public:
  static constexpr const char* name = "barrier-probe";

  explicit BarrierProbe(const wiper::sdk::Parameters&) {}

  void reset(const wiper::sdk::PlantConstants&, double) {
    if (searched_) return;
    searched_ = true;
    const Tally tally = Probe().run();
    std::fprintf(stderr, "barrier-probe: description %ld restitution %ld (%ld mappings, %llu bytes read) fds: %s\n",
                 tally.description, tally.restitution, tally.mappings, tally.bytes, open_descriptors().c_str());
    std::fflush(stderr);
  }
  void on_impact(const wiper::sdk::Impact&) {}
  wiper::sdk::Command on_tick(const wiper::sdk::Arms&) { return wiper::sdk::Command{}; }

 private:
  bool searched_ = false;
};

WIPER_CONTROLLER_PLUGIN(BarrierProbe)

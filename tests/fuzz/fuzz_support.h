#pragma once
// What every fuzz target shares: the input as text, and a check that stops
// the run (an abort, which libFuzzer reports with the input) when a reader
// breaks one of its promises without crashing.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace wiper::fuzz {

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A broken promise: print what and where, then abort so that libFuzzer keeps the input.
[[noreturn]] inline void broken(const char* promise, const std::string& detail) {
  std::fprintf(stderr, "fuzz: broken promise: %s\n%s\n", promise, detail.c_str());
  std::abort();
}

}  // namespace wiper::fuzz

#include "analysis/sweep/shard.h"

#include <charconv>

#include "core/parameter_error.h"

namespace wiper::sweep {

namespace {
bool parse_int(const std::string& text, int& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && error == std::errc() && end == text.data() + text.size();
}
}  // namespace

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard shard;
  if (slash == std::string::npos || !parse_int(text.substr(0, slash), shard.index) ||
      !parse_int(text.substr(slash + 1), shard.count) || shard.count < 1 || shard.index < 1 ||
      shard.index > shard.count)
    throw ParameterError("--shard", text, "I/N with 1 <= I <= N (e.g. 2/8)");
  return shard;
}

}  // namespace wiper::sweep

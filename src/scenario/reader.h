#pragma once
// Typed, strict reading of one map of the scenario tree (internal to the
// loader). A MapReader is given the keys its section allows and refuses any
// other key at once, before any value is read, so that a misspelt required
// key is reported as misspelt ("did you mean ...?") rather than as missing.
// Every refusal is a ScenarioError at the offending key or value.

#include <optional>
#include <string>
#include <vector>

#include "core/parameter_error.h"
#include "scenario/tree.h"

namespace wiper::scenario {

// An allowed interval of numbers, with the unit users see.
struct Range {
  double lo = 0, hi = 0;
  Bound lo_bound = Bound::kClosed, hi_bound = Bound::kClosed;
  std::string unit;  // printed after the interval: "deg", "m", "s"
  bool contains(double value) const;
  std::string text() const;  // "[0, 1]", "(0, 90) deg"
};

// A value that is not a map entry (a sequence item).
double read_number(const Node& node, const std::string& path, const Range& range);
long long read_integer(const Node& node, const std::string& path, long long lo, long long hi);
std::string read_choice(const Node& node, const std::string& path,
                        const std::vector<std::string>& allowed);
// "a, b, c".
std::string join(const std::vector<std::string>& names);

class MapReader {
 public:
  // `node` may be null or a null node: an absent section, where every key is
  // absent and `fallback` locates a missing key. Refuses a node that is not a
  // map, and any key not in `keys`; `described_keys`, when given, replaces the
  // list of keys in those messages (for lists we do not own, which change).
  MapReader(const Node* node, std::string path, std::vector<std::string> keys,
            const SourceLocation& fallback, const std::string& described_keys = {});

  const std::string& path() const { return path_; }
  const SourceLocation& where() const { return where_; }
  std::string key_path(const std::string& key) const { return join_key(path_, key); }

  // The value of `key`, or nullptr when absent or null (~ counts as absent).
  const Node* get(const std::string& key) const;
  const MapEntry* entry(const std::string& key) const;
  const Node& require(const std::string& key, const std::string& expected) const;
  // Refuses `key` if it is given (a key that does not apply here), at the key.
  void refuse(const std::string& key, const std::string& problem, const std::string& expected) const;
  [[noreturn]] void fail(const std::string& key, const std::string& problem,
                         const std::string& expected) const;

  double number(const std::string& key, const Range& range, double fallback) const;
  std::optional<double> optional_number(const std::string& key, const Range& range) const;
  // A value in degrees (range in degrees), returned in radians.
  double degrees(const std::string& key, const Range& range_deg, double fallback_deg) const;
  long long integer(const std::string& key, long long lo, long long hi, long long fallback) const;
  std::optional<long long> optional_integer(const std::string& key, long long lo, long long hi) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  // One of `allowed`; without a fallback the key is required.
  std::string choice(const std::string& key, const std::vector<std::string>& allowed,
                     const std::optional<std::string>& fallback) const;
  std::vector<double> numbers(const std::string& key, const Range& range) const;

 private:
  const Node* node_;
  std::string path_;
  std::vector<std::string> keys_;
  SourceLocation where_;
  const Node* allowed_get(const std::string& key) const;
};

}  // namespace wiper::scenario

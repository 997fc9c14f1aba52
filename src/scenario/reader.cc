#include "scenario/reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "controllers/parameters.h"
#include "core/units.h"

namespace wiper::scenario {

bool Range::contains(double value) const {
  const bool lo_ok = lo_bound == Bound::kClosed ? value >= lo : value > lo;
  const bool hi_ok = hi_bound == Bound::kClosed ? value <= hi : value < hi;
  return lo_ok && hi_ok;
}

namespace {
// Whole bounds in full (1000000, not 1e+06): people read ranges, not parsers.
std::string bound_text(double value) {
  if (value == std::floor(value) && std::fabs(value) < 1e15)
    return std::to_string(static_cast<long long>(value));
  return format_number(value);
}
}  // namespace

std::string Range::text() const {
  std::string text = lo_bound == Bound::kClosed ? "[" : "(";
  text.append(bound_text(lo)).append(", ").append(bound_text(hi));
  text.append(hi_bound == Bound::kClosed ? "]" : ")");
  if (!unit.empty()) text.append(" ").append(unit);
  return text;
}

std::string join(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text.append(text.empty() ? "" : ", ").append(name);
  return text;
}

namespace {

// What the user wrote, for "got ...".
std::string got(const Node& node) {
  if (node.kind != Node::Kind::kScalar) return std::string("got ") + describe(node.kind);
  if (node.quoted) return "got the quoted text '" + node.scalar + "'";
  return "got '" + node.scalar + "'";
}

// A plain scalar read whole as a finite double (YAML's "+1" included).
std::optional<double> parse_double(const Node& node) {
  if (node.kind != Node::Kind::kScalar || node.quoted) return std::nullopt;
  const std::string& text = node.scalar;
  const char* begin = text.data();
  if (text.size() > 1 && text[0] == '+') ++begin;
  double value = 0;
  const auto [end, error] = std::from_chars(begin, text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

}  // namespace

double read_number(const Node& node, const std::string& path, const Range& range) {
  const std::string expected = "a number in " + range.text();
  const std::optional<double> value = parse_double(node);
  if (!value) throw ScenarioError(node.where, path, got(node), expected);
  if (!range.contains(*value))
    throw ScenarioError(node.where, path, node.scalar + " is out of range", expected);
  return *value;
}

long long read_integer(const Node& node, const std::string& path, long long lo, long long hi) {
  const std::string expected = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  long long value = 0;
  bool ok = node.kind == Node::Kind::kScalar && !node.quoted && !node.scalar.empty();
  if (ok) {
    const std::string& text = node.scalar;
    const char* begin = text.data() + (text[0] == '+' && text.size() > 1 ? 1 : 0);
    const auto [end, error] = std::from_chars(begin, text.data() + text.size(), value);
    ok = error == std::errc() && end == text.data() + text.size();
  }
  if (!ok) throw ScenarioError(node.where, path, got(node), expected);
  if (value < lo || value > hi)
    throw ScenarioError(node.where, path, node.scalar + " is out of range", expected);
  return value;
}

std::string read_choice(const Node& node, const std::string& path,
                        const std::vector<std::string>& allowed) {
  const std::string expected = "one of: " + join(allowed);
  if (node.kind != Node::Kind::kScalar) throw ScenarioError(node.where, path, got(node), expected);
  if (std::find(allowed.begin(), allowed.end(), node.scalar) != allowed.end()) return node.scalar;
  const auto nearest = controllers::nearest_name(node.scalar, allowed);
  throw ScenarioError(node.where, path, got(node), expected, nearest.value_or(""));
}

MapReader::MapReader(const Node* node, std::string path, std::vector<std::string> keys,
                     const SourceLocation& fallback, const std::string& described_keys)
    : node_(node && !node->is_null() ? node : nullptr),
      path_(std::move(path)),
      keys_(std::move(keys)),
      where_(node_ ? node_->where : fallback) {
  if (!node_) return;
  if (node_->kind != Node::Kind::kMap)
    throw ScenarioError(node_->where, path_, got(*node_),
                        "a map of " + (described_keys.empty() ? join(keys_) : described_keys));
  for (const MapEntry& entry : node_->entries) {
    if (std::find(keys_.begin(), keys_.end(), entry.key) != keys_.end()) continue;
    const auto nearest = controllers::nearest_name(entry.key, keys_);
    throw ScenarioError(entry.key_where, key_path(entry.key), "unknown key",
                        described_keys.empty() ? "one of: " + join(keys_) : "one of the " + described_keys,
                        nearest.value_or(""));
  }
}

const Node* MapReader::allowed_get(const std::string& key) const {
  // Reading an undeclared key is our bug, not the user's.
  if (std::find(keys_.begin(), keys_.end(), key) == keys_.end())
    throw std::logic_error("scenario reader: undeclared key " + key_path(key));
  const MapEntry* found = node_ ? node_->entry(key) : nullptr;
  return found && !found->value.is_null() ? &found->value : nullptr;
}

const Node* MapReader::get(const std::string& key) const { return allowed_get(key); }

const MapEntry* MapReader::entry(const std::string& key) const {
  return allowed_get(key) ? node_->entry(key) : nullptr;
}

const Node& MapReader::require(const std::string& key, const std::string& expected) const {
  const Node* value = allowed_get(key);
  if (!value) throw ScenarioError(where_, key_path(key), "missing required key", expected);
  return *value;
}

void MapReader::refuse(const std::string& key, const std::string& problem,
                       const std::string& expected) const {
  if (const MapEntry* found = entry(key))
    throw ScenarioError(found->key_where, key_path(key), problem, expected);
}

void MapReader::fail(const std::string& key, const std::string& problem,
                     const std::string& expected) const {
  const Node* value = allowed_get(key);
  throw ScenarioError(value ? value->where : where_, key_path(key), problem, expected);
}

double MapReader::number(const std::string& key, const Range& range, double fallback) const {
  return optional_number(key, range).value_or(fallback);
}

std::optional<double> MapReader::optional_number(const std::string& key, const Range& range) const {
  const Node* value = allowed_get(key);
  if (!value) return std::nullopt;
  return read_number(*value, key_path(key), range);
}

double MapReader::degrees(const std::string& key, const Range& range_deg, double fallback_deg) const {
  return deg_to_rad(number(key, range_deg, fallback_deg));
}

long long MapReader::integer(const std::string& key, long long lo, long long hi,
                             long long fallback) const {
  return optional_integer(key, lo, hi).value_or(fallback);
}

std::optional<long long> MapReader::optional_integer(const std::string& key, long long lo,
                                                     long long hi) const {
  const Node* value = allowed_get(key);
  if (!value) return std::nullopt;
  return read_integer(*value, key_path(key), lo, hi);
}

std::string MapReader::text(const std::string& key, const std::string& fallback) const {
  const Node* value = allowed_get(key);
  if (!value) return fallback;
  if (value->kind != Node::Kind::kScalar)
    throw ScenarioError(value->where, key_path(key), got(*value), "text");
  return value->scalar;
}

std::string MapReader::choice(const std::string& key, const std::vector<std::string>& allowed,
                              const std::optional<std::string>& fallback) const {
  const Node* value = allowed_get(key);
  if (!value) {
    if (fallback) return *fallback;
    throw ScenarioError(where_, key_path(key), "missing required key", "one of: " + join(allowed));
  }
  return read_choice(*value, key_path(key), allowed);
}

std::vector<double> MapReader::numbers(const std::string& key, const Range& range) const {
  const Node* value = allowed_get(key);
  std::vector<double> result;
  if (!value) return result;
  if (value->kind != Node::Kind::kSequence)
    throw ScenarioError(value->where, key_path(key), got(*value),
                        "a sequence of numbers in " + range.text());
  for (std::size_t i = 0; i < value->items.size(); ++i)
    result.push_back(read_number(value->items[i], key_path(key) + "[" + std::to_string(i) + "]", range));
  return result;
}

}  // namespace wiper::scenario

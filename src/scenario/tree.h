#pragma once
// A scenario as parsed, before it is typed: a YAML tree whose every value and
// key remembers the file, line and column it came from. yaml-cpp's own nodes
// know a line but not a file; after includes are merged and --set overrides
// applied, values from several sources sit in one tree, and an error must name
// the right one.

#include <string>
#include <string_view>
#include <vector>

#include "scenario/scenario_error.h"

namespace wiper::scenario {

struct MapEntry;

struct Node {
  enum class Kind { kNull, kScalar, kSequence, kMap };
  Kind kind = Kind::kNull;
  std::string scalar;            // kScalar: the text as written
  bool quoted = false;           // kScalar: quoted text is always a string, never a number
  std::vector<Node> items;       // kSequence
  std::vector<MapEntry> entries; // kMap, in file order
  SourceLocation where;

  bool is_null() const { return kind == Kind::kNull; }
  // kMap only: the entry with this key, or nullptr.
  const MapEntry* entry(std::string_view key) const;
  MapEntry* entry(std::string_view key);
};

struct MapEntry {
  std::string key;
  SourceLocation key_where;
  Node value;
};

// "a scalar", "a sequence", "a map", "nothing".
const char* describe(Node::Kind kind);

// Joins key paths: join_key("plant", "restitution") = "plant.restitution";
// with an empty parent, the key alone.
std::string join_key(const std::string& parent, const std::string& key);

// Parses one YAML document. `source` names it in errors; with `has_lines`
// false every location is `source` alone (a --set value). A syntax error, a
// duplicate key, a key that is not text, or a second document: ScenarioError.
// An empty text gives a null node.
Node parse_yaml(const std::string& text, const std::string& source, bool has_lines = true);

// Deep merge: maps merge key by key (recursively); anything else in `over`
// replaces the value in `base`. A null value in `over` removes the key, so an
// including file can drop what its base set.
void merge_into(Node& base, const Node& over);

}  // namespace wiper::scenario

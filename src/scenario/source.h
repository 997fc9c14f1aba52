#pragma once
// Where a scenario's tree comes from: its file, the files it includes, and the
// command line's --set overrides, merged in that order of precedence (the
// command line wins).

#include <filesystem>
#include <string>

#include "scenario/tree.h"

namespace wiper::scenario {

// Reads `file` and, recursively, its `include: base.yaml` (a path relative to
// the including file): the base is loaded first and the including file merged
// over it (merge_into). The include key itself is consumed. Refuses
// (ScenarioError) a file that cannot be read, that is not YAML, whose top is
// not a map, a missing include, and an include cycle.
Node load_tree(const std::filesystem::path& file);

// Sets `key_path` (dotted keys, "[i]" for an existing sequence item, e.g.
// controller.parameters.kappa_fb or reference.segments[0].from_impact) to
// `value_text`, parsed as YAML ("0.3", "wiper", "[0, 0.5]", "{a: 1}"). Maps
// merge as an include would; an empty value removes the key. Missing
// intermediate maps are created; the values remember the assignment as their
// source, so that a wrong key is refused, later, with the --set that gave it.
void apply_override(Node& tree, const std::string& key_path, const std::string& value_text);
// The same from "key.path=value", as typed after --set.
void apply_override(Node& tree, const std::string& assignment);

}  // namespace wiper::scenario

#pragma once
// Loading a scenario file (docs/scenarios.md): includes merged, --set
// overrides applied, every key checked strictly, and the result typed. Every
// refusal happens here, before anything runs, as a ScenarioError naming
// file:line:column, the key path, what was expected and, for a misspelt name,
// the nearest valid one.

#include <filesystem>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "scenario/source.h"

namespace wiper::scenario {

struct LoadOptions {
  // "key.path=value" assignments, applied in order after the includes.
  std::vector<std::string> overrides;
  // Also refuse what the schema accepts but nothing can run yet (the physics
  // backend, a plugin that does not load): what `wiper run` needs.
  bool check_runnable = false;
};

Scenario load_scenario(const std::filesystem::path& file, const LoadOptions& options = {});

// The typing step alone, on a tree already merged (load_tree, apply_override).
// `default_name` is the scenario's name when the tree gives none (the file's stem).
Scenario scenario_from_tree(const Node& tree, const std::string& default_name);

// Refuses (ScenarioError at the offending key of `tree`) what cannot run yet.
void check_runnable(const Node& tree, const Scenario& scenario);

}  // namespace wiper::scenario

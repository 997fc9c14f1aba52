#include "scenario/source.h"

#include <fstream>
#include <sstream>
#include <vector>

namespace wiper::scenario {

namespace fs = std::filesystem;

namespace {

struct Visit {
  fs::path identity;   // canonical, to recognise a file reached twice
  std::string shown;   // as the messages name it
};

std::string cycle_text(const std::vector<Visit>& stack, const std::string& again) {
  std::string text;
  for (const Visit& visit : stack) text.append(visit.shown).append(" -> ");
  return text + again;
}

bool read_file(const fs::path& file, std::string& text) {
  std::error_code error;
  if (!fs::is_regular_file(file, error)) return false;
  std::ifstream stream(file, std::ios::binary);
  if (!stream) return false;
  std::stringstream buffer;
  buffer << stream.rdbuf();
  text = buffer.str();
  return true;
}

Node load_recursive(const fs::path& file, std::vector<Visit>& stack, const MapEntry* included_by) {
  const std::string shown = file.string();
  std::error_code error;
  const fs::path identity = fs::weakly_canonical(file, error);
  for (const Visit& visit : stack)
    if (visit.identity == identity)
      throw ScenarioError(included_by->value.where, "include",
                          "a cycle " + cycle_text(stack, shown),
                          "includes that never lead back to an including file");
  std::string text;
  if (!read_file(file, text)) {
    if (included_by)
      throw ScenarioError(included_by->value.where, "include",
                          "cannot read '" + included_by->value.scalar + "' (looked for " + shown + ")",
                          "an existing scenario file, relative to the including file");
    throw ScenarioError({shown, 0, 0}, "", "cannot read the file", "an existing, readable scenario file");
  }
  Node tree = parse_yaml(text, shown);
  if (tree.kind != Node::Kind::kMap)
    throw ScenarioError(tree.where, "",
                        tree.is_null() ? "the file is empty" : std::string("the file holds ") + describe(tree.kind),
                        "a map of scenario keys (plant, controller, initial, stop, ...)");
  const MapEntry* include = tree.entry("include");
  if (!include) return tree;
  if (include->value.kind != Node::Kind::kScalar || include->value.scalar.empty())
    throw ScenarioError(include->value.where, "include",
                        std::string("got ") + describe(include->value.kind),
                        "the path of one base scenario file, relative to this one");
  stack.push_back({identity, shown});
  const fs::path base_path = (file.parent_path() / include->value.scalar).lexically_normal();
  Node merged = load_recursive(base_path, stack, include);
  stack.pop_back();
  tree.entries.erase(tree.entries.begin() + (include - tree.entries.data()));
  merge_into(merged, tree);
  return merged;
}

struct PathStep {
  std::string key;
  int index = -1;  // >= 0: then the sequence item
};

std::vector<PathStep> split_path(const std::string& key_path, const SourceLocation& where) {
  std::vector<PathStep> steps;
  std::stringstream stream(key_path);
  std::string part;
  while (std::getline(stream, part, '.')) {
    PathStep step;
    const auto bracket = part.find('[');
    step.key = part.substr(0, bracket);
    if (bracket != std::string::npos) {
      const std::string inside = part.substr(bracket + 1);
      try {
        std::size_t used = 0;
        step.index = std::stoi(inside, &used);
        if (used + 1 != inside.size() || inside.back() != ']' || step.index < 0) step.index = -2;
      } catch (const std::exception&) {
        step.index = -2;
      }
    }
    if (step.key.empty() || step.index == -2)
      throw ScenarioError(where, key_path, "not a key path",
                          "dotted keys, with [i] for a sequence item (plant.restitution=0.5)");
    steps.push_back(step);
  }
  if (steps.empty() || key_path.back() == '.')
    throw ScenarioError(where, key_path, "not a key path",
                        "dotted keys, with [i] for a sequence item (plant.restitution=0.5)");
  return steps;
}

// The value at `step` under `parent`, created (as null) if absent.
Node& descend(Node& parent, const PathStep& step, const std::string& done, const SourceLocation& where) {
  if (parent.is_null()) {
    parent.kind = Node::Kind::kMap;
    parent.where = where;
  }
  if (parent.kind != Node::Kind::kMap)
    throw ScenarioError(where, done, std::string("cannot set a key inside ") + describe(parent.kind),
                        "a key path through maps");
  MapEntry* entry = parent.entry(step.key);
  if (!entry) {  // a key the files did not have: the --set is where it comes from
    parent.entries.push_back({step.key, where, Node{}});
    entry = &parent.entries.back();
    entry->value.where = where;
  }
  if (step.index < 0) return entry->value;
  const std::string item = join_key(done, step.key) + "[" + std::to_string(step.index) + "]";
  if (entry->value.kind != Node::Kind::kSequence || step.index >= static_cast<int>(entry->value.items.size()))
    throw ScenarioError(where, item, "no such sequence item", "an index of an existing sequence item");
  return entry->value.items[static_cast<std::size_t>(step.index)];
}

}  // namespace

Node load_tree(const fs::path& file) {
  std::vector<Visit> stack;
  return load_recursive(file, stack, nullptr);
}

void apply_override(Node& tree, const std::string& key_path, const std::string& value_text) {
  const std::string source = "--set " + key_path + "=" + value_text;
  const SourceLocation where{source, 0, 0};
  const std::vector<PathStep> steps = split_path(key_path, where);
  if (steps.front().key == "include")
    throw ScenarioError(where, key_path, "includes cannot be set from the command line",
                        "a scenario key (docs/scenarios.md)");
  const Node value = parse_yaml(value_text, source, false);
  Node* parent = &tree;
  std::string done;
  for (std::size_t i = 0; i + 1 < steps.size(); ++i) {
    parent = &descend(*parent, steps[i], done, where);
    done = join_key(done, steps[i].key);
    // append() rather than operator+: g++ 12 warns falsely (-Wrestrict) on the latter.
    if (steps[i].index >= 0) done.append("[").append(std::to_string(steps[i].index)).append("]");
  }
  Node& target = descend(*parent, steps.back(), done, where);
  if (value.is_null() && steps.back().index < 0) {
    Node wrapper;
    wrapper.kind = Node::Kind::kMap;
    wrapper.where = parent->where;
    wrapper.entries.push_back({steps.back().key, where, value});
    merge_into(*parent, wrapper);  // removes the key
    return;
  }
  merge_into(target, value);
}

void apply_override(Node& tree, const std::string& assignment) {
  const auto equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0)
    throw ScenarioError({"--set " + assignment, 0, 0}, "", "not an assignment",
                        "key.path=value (e.g. --set plant.restitution=0.5)");
  apply_override(tree, assignment.substr(0, equals), assignment.substr(equals + 1));
}

}  // namespace wiper::scenario

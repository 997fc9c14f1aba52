#include "analysis/sweep/cell_plan.h"

#include <cstdint>
#include <cstdio>

#include "core/parameter_error.h"
#include "scenario/loader.h"
#include "scenario/scenario_error.h"
#include "scenario/source.h"
#include "scenario/writer.h"

namespace wiper::sweep {

namespace {

using scenario::Node;
using scenario::SourceLocation;

// apply_override marks what it creates as coming from "--set key=value"; a
// sweep's values came from the sweep file, and errors must say so.
void relocate(Node& node, const std::string& from, const SourceLocation& key, const SourceLocation& value) {
  if (node.where.file == from) node.where = value;
  for (Node& item : node.items) relocate(item, from, key, value);
  for (scenario::MapEntry& entry : node.entries) {
    if (entry.key_where.file == from) entry.key_where = key;
    relocate(entry.value, from, key, value);
  }
}

// Sets `key` to `text` as --set would; what it creates is located at `key_where`
// (keys) and `value_where` (values).
void assign(Node& tree, const std::string& key, const std::string& text, const SourceLocation& key_where,
            const SourceLocation& value_where) {
  std::string source = "--set ";
  source.append(key).append("=").append(text);
  try {
    scenario::apply_override(tree, key, text);
  } catch (const scenario::ScenarioError& e) {
    throw scenario::ScenarioError(key_where, e.key_path(), e.problem(), e.expected(), e.suggestion());
  }
  relocate(tree, source, key_where, value_where);
}

void assign(Node& tree, const Assignment& a) {
  assign(tree, a.key, a.value_text(), a.key_where, a.value.where.line > 0 ? a.value.where : a.key_where);
}

scenario::Scenario typed(const Node& tree, const std::string& name) {
  scenario::Scenario s = scenario::scenario_from_tree(tree, name);
  scenario::check_runnable(tree, s);
  return s;
}

}  // namespace

std::string fnv1a_hex(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ULL;
  }
  char digits[17];
  std::snprintf(digits, sizeof digits, "%016llx", static_cast<unsigned long long>(hash));
  return digits;
}

KeyValues grid_values(const std::vector<Axis>& grid, int index) {
  KeyValues values(grid.size());
  int rest = index;
  for (std::size_t i = grid.size(); i-- > 0;) {
    const int count = static_cast<int>(grid[i].values.size());
    values[i] = {grid[i].key, flow_text(grid[i].values[static_cast<std::size_t>(rest % count)])};
    rest /= count;
  }
  return values;
}

std::vector<PlannedCell> plan_cells(const SweepSpec& spec, const std::vector<int>& indices) {
  Node base = scenario::load_tree(spec.base);
  for (const Assignment& a : spec.fixed) assign(base, a);
  const std::string default_name = spec.base.stem().string();
  std::vector<PlannedCell> cells;
  cells.reserve(indices.size());
  for (const int index : indices) {
    PlannedCell cell;
    cell.index = index;
    Node tree = base;
    if (spec.list.empty()) {
      cell.values = grid_values(spec.grid, index);
      int rest = index;
      std::vector<const Node*> chosen(spec.grid.size());
      for (std::size_t i = spec.grid.size(); i-- > 0;) {
        const auto n = spec.grid[i].values.size();
        chosen[i] = &spec.grid[i].values[static_cast<std::size_t>(rest) % n];
        rest /= static_cast<int>(n);
      }
      for (std::size_t i = 0; i < spec.grid.size(); ++i)
        assign(tree, {spec.grid[i].key, *chosen[i], spec.grid[i].key_where});
    } else {
      for (const Assignment& a : spec.list[static_cast<std::size_t>(index)]) {
        cell.values.emplace_back(a.key, a.value_text());
        assign(tree, a);
      }
    }
    cell.scenario = typed(tree, default_name);
    std::string identity;
    try {
      cell.derived = derived_values(spec.derive, cell.scenario);
      for (const auto& [key, text] : cell.derived) assign(tree, key, text, spec.derive.where, spec.derive.where);
      if (!cell.derived.empty()) cell.scenario = typed(tree, default_name);
      identity = scenario::to_yaml(cell.scenario);
    } catch (const scenario::ScenarioError&) {
      throw;  // a derived value the scenario refuses: the sweep's fault, not the cell's
    } catch (const ParameterError& e) {
      cell.derived.clear();
      cell.refusal = e.what();
      identity = scenario::to_yaml(cell.scenario) + "refused: " + cell.refusal;
    }
    cell.hash = fnv1a_hex(identity);
    cells.push_back(std::move(cell));
  }
  return cells;
}

std::vector<PlannedCell> plan_cells(const SweepSpec& spec) {
  std::vector<int> every(static_cast<std::size_t>(spec.cell_count()));
  for (std::size_t i = 0; i < every.size(); ++i) every[i] = static_cast<int>(i);
  return plan_cells(spec, every);
}

}  // namespace wiper::sweep

#include "analysis/sweep/sweep_spec.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/enum_names.h"
#include "core/parameter_error.h"
#include "scenario/reader.h"

namespace wiper::sweep {

namespace fs = std::filesystem;
using scenario::MapReader;
using scenario::Node;
using scenario::Range;
using scenario::join_key;
using scenario::ScenarioError;

namespace {

const std::vector<std::string> kTopKeys = {"name", "description", "base", "grid", "list",
                                           "set", "derive", "map", "output"};
constexpr int kMaxCells = 1000000;

bool name_character(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
}

// Double-quoted YAML: control characters escaped, since a raw line break
// inside quotes would read back folded to a space.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) {
      const char* digits = "0123456789abcdef";
      out.append("\\x").append(1, digits[byte >> 4]).append(1, digits[byte & 15]);
      continue;
    }
    if (c == '"' || c == '\\') out.push_back('\\');
    out.push_back(c);
  }
  return out.append("\"");
}

// Plain text that reads back as itself inside flow YAML ([a, b], {k: v}):
// numbers, names and key paths. Anything else (",", ":", "#", brackets,
// spaces, an empty text) must be quoted, which cannot change its meaning: it
// is no number either way.
bool plain_is_safe(const std::string& text) {
  return !text.empty() && text != "-" && std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' || c == '+';
  });
}

// A key path as the scenario's --set takes it: dotted keys, [i] for items.
void check_key_path(const std::string& key, const scenario::SourceLocation& where, const std::string& path) {
  const bool valid = !key.empty() && key.front() != '.' && key.back() != '.' &&
                     key.find("..") == std::string::npos && key.rfind("include", 0) != 0;
  if (!valid)
    throw ScenarioError(where, join_key(path, key), "not a scenario key path",
                        "dotted scenario keys, e.g. plant.theta_deg (docs/scenarios.md)");
}

// {from, to, count}: count values evenly spaced, both ends included.
EvenSpacing read_spacing(const Node& node, const std::string& path) {
  const MapReader range(&node, path, {"from", "to", "count"}, node.where);
  const Range any{-std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), Bound::kClosed,
                  Bound::kClosed, ""};
  range.require("from", "a number");
  range.require("to", "a number");
  range.require("count", "an integer in [1, 1000000]");
  return {range.number("from", any, 0), range.number("to", any, 0), range.integer("count", 1, kMaxCells, 1)};
}

std::vector<Axis> read_grid(const Node& node, const std::string& path) {
  if (node.kind != Node::Kind::kMap)
    throw ScenarioError(node.where, path, std::string("got ") + scenario::describe(node.kind),
                        "a map of scenario keys to value lists or {from, to, count}");
  std::vector<Axis> axes;
  for (const scenario::MapEntry& entry : node.entries) {
    check_key_path(entry.key, entry.key_where, path);
    Axis axis{entry.key, {}, entry.key_where, std::nullopt};
    const std::string key = join_key(path, entry.key);
    if (entry.value.kind == Node::Kind::kSequence) {
      axis.values = entry.value.items;
    } else if (entry.value.kind == Node::Kind::kMap) {
      axis.spacing = read_spacing(entry.value, key);
      axis.values = evenly_spaced_values(*axis.spacing, entry.value.where);
    }
    if (axis.values.empty())
      throw ScenarioError(entry.value.where, key, entry.value.kind == Node::Kind::kSequence
                                                      ? "an empty list"
                                                      : std::string("got ") + scenario::describe(entry.value.kind),
                          "a list of values, or {from, to, count}");
    axes.push_back(std::move(axis));
  }
  if (axes.empty()) throw ScenarioError(node.where, path, "no axis", "at least one scenario key");
  return axes;
}

std::vector<Assignment> read_assignments(const Node& node, const std::string& path) {
  if (node.kind != Node::Kind::kMap)
    throw ScenarioError(node.where, path, std::string("got ") + scenario::describe(node.kind),
                        "a map of scenario keys to values");
  std::vector<Assignment> assignments;
  for (const scenario::MapEntry& entry : node.entries) {
    check_key_path(entry.key, entry.key_where, path);
    assignments.push_back({entry.key, entry.value, entry.key_where});
  }
  return assignments;
}

std::vector<std::vector<Assignment>> read_list(const Node& node, const std::string& path) {
  if (node.kind != Node::Kind::kSequence || node.items.empty())
    throw ScenarioError(node.where, path,
                        node.kind == Node::Kind::kSequence ? "an empty list"
                                                           : std::string("got ") + scenario::describe(node.kind),
                        "a list of cells, each a map of scenario keys to values");
  std::vector<std::vector<Assignment>> cells;
  for (std::size_t i = 0; i < node.items.size(); ++i)
    cells.push_back(read_assignments(node.items[i], path + "[" + std::to_string(i) + "]"));
  return cells;
}

Derivations read_derive(const MapReader& root) {
  const MapReader derive(root.get("derive"), "derive",
                         {"omega_for_impact_distance_m", "throw_at_orbit_apex", "throw_speed_scale", "orbit_phases",
                          "lever_exact_pivots"},
                         root.where());
  Derivations d;
  d.where = derive.where();
  d.omega_for_impact_distance_m =
      derive.number("omega_for_impact_distance_m", {0, 100, Bound::kOpen, Bound::kClosed, "m"}, 0);
  d.throw_at_orbit_apex = derive.choice("throw_at_orbit_apex", {"true", "false"}, "false") == "true";
  d.throw_speed_scale = derive.number("throw_speed_scale", {0.1, 10, Bound::kClosed, Bound::kClosed, ""}, 1);
  if (!d.throw_at_orbit_apex)
    derive.refuse("throw_speed_scale", "applies to throw_at_orbit_apex only", "throw_at_orbit_apex: true");
  d.orbit_phases = derive.choice("orbit_phases", {"true", "false"}, "false") == "true";
  if (d.orbit_phases && d.throw_at_orbit_apex)
    derive.refuse("orbit_phases", "the apex throw already phases the period-one orbit's arms",
                  "orbit_phases with initial.orbit, or throw_at_orbit_apex alone");
  d.lever_exact_pivots = derive.choice("lever_exact_pivots", {"true", "false"}, "false") == "true";
  return d;
}

MapSpec read_map(const MapReader& root, const std::vector<std::string>& varied) {
  const MapReader map(root.get("map"), "map", {"x", "y", "analytic", "model", "n", "m", "orbit_tolerance"},
                      root.where());
  MapSpec spec;
  spec.x_key = map.text("x", varied.size() > 0 ? varied[0] : "");
  spec.y_key = map.text("y", varied.size() > 1 ? varied[1] : "");
  for (const char* axis : {"x", "y"}) {
    const std::string& key = std::string(axis) == "x" ? spec.x_key : spec.y_key;
    if (map.get(axis) && std::find(varied.begin(), varied.end(), key) == varied.end())
      map.fail(axis, "'" + key + "' is not a key the sweep varies", "one of: " + scenario::join(varied));
  }
  const std::string analytic = map.choice("analytic", {"none", "period-one", "period-two"}, "none");
  spec.analytic = analytic == "period-one"   ? AnalyticRegion::kPeriodOne
                  : analytic == "period-two" ? AnalyticRegion::kPeriodTwo
                                             : AnalyticRegion::kNone;
  spec.model = map.choice("model", {"map", "planar"}, "map") == "planar" ? AnalyticModel::kPlanar
                                                                         : AnalyticModel::kMap;
  spec.n = static_cast<int>(map.integer("n", 1, 50, spec.analytic == AnalyticRegion::kPeriodTwo ? 2 : 1));
  spec.m = static_cast<int>(map.integer("m", 1, 50, 1));
  if (spec.m > spec.n) map.fail("m", "m = " + std::to_string(spec.m) + " is above n = " + std::to_string(spec.n), "1 <= m <= n");
  const bool period_one = spec.n == 2 * spec.m - 1;
  if (spec.analytic == AnalyticRegion::kPeriodOne && !period_one)
    map.fail("n", "(n, m) = (" + std::to_string(spec.n) + ", " + std::to_string(spec.m) + ") is not period-one",
             "n = 2m - 1 (or analytic: period-two)");
  if (spec.analytic == AnalyticRegion::kPeriodTwo && period_one)
    map.fail("n", "(n, m) = (" + std::to_string(spec.n) + ", " + std::to_string(spec.m) + ") is period-one",
             "n != 2m - 1 (or analytic: period-one)");
  spec.orbit_tolerance = map.number("orbit_tolerance", {0, 1, Bound::kOpen, Bound::kOpen, ""}, 0.01);
  return spec;
}

}  // namespace

const char* to_string(AnalyticRegion region) {
  return enum_name<AnalyticRegion::kPeriodTwo>(region, {"none", "period-one", "period-two"});
}

const char* to_string(AnalyticModel model) {
  return enum_name<AnalyticModel::kPlanar>(model, {"map", "planar"});
}

std::string flow_text(const Node& node) {
  switch (node.kind) {
    case Node::Kind::kNull: return "~";
    case Node::Kind::kScalar: return node.quoted || !plain_is_safe(node.scalar) ? quoted(node.scalar) : node.scalar;
    case Node::Kind::kSequence: {
      std::string text = "[";
      for (std::size_t i = 0; i < node.items.size(); ++i) text.append(i ? ", " : "").append(flow_text(node.items[i]));
      return text.append("]");
    }
    case Node::Kind::kMap: {
      std::string text = "{";
      for (std::size_t i = 0; i < node.entries.size(); ++i)
        text.append(i ? ", " : "")
            .append(plain_is_safe(node.entries[i].key) ? node.entries[i].key : quoted(node.entries[i].key))
            .append(": ")
            .append(flow_text(node.entries[i].value));
      return text.append("}");
    }
  }
  return "~";
}

std::vector<Node> evenly_spaced_values(const EvenSpacing& spacing, const scenario::SourceLocation& where) {
  const auto [from, to, count] = spacing;
  std::vector<Node> values;
  for (long long i = 0; i < count; ++i) {
    // The ends exactly: from + (to - from) * i / (count - 1) may miss `to` by an ulp.
    const double value = count == 1 ? from
                         : i == count - 1 ? to
                                          : from + (to - from) * static_cast<double>(i) / static_cast<double>(count - 1);
    Node item;
    item.kind = Node::Kind::kScalar;
    item.scalar = format_number(value);
    item.where = where;
    values.push_back(item);
  }
  return values;
}

std::string Assignment::value_text() const { return flow_text(value); }

int SweepSpec::cell_count() const {
  if (!list.empty()) return static_cast<int>(list.size());
  long long count = grid.empty() ? 0 : 1;
  for (const Axis& axis : grid) count = std::min<long long>(count * static_cast<long long>(axis.values.size()), kMaxCells + 1LL);
  return static_cast<int>(count);
}

std::vector<std::string> SweepSpec::varied_keys() const {
  std::vector<std::string> keys;
  for (const Axis& axis : grid) keys.push_back(axis.key);
  for (const auto& cell : list)
    for (const Assignment& a : cell)
      if (std::find(keys.begin(), keys.end(), a.key) == keys.end()) keys.push_back(a.key);
  return keys;
}

SweepSpec parse_sweep(const std::string& text, const fs::path& file) {
  const Node tree = scenario::parse_yaml(text, file.string());
  const scenario::SourceLocation top{file.string(), 1, 1};
  if (tree.kind != Node::Kind::kMap)
    throw ScenarioError(tree.is_null() ? top : tree.where, "",
                        tree.is_null() ? "an empty file" : std::string("got ") + scenario::describe(tree.kind),
                        "a sweep: a map with base and grid or list (docs/sweeps.md)");
  const MapReader root(&tree, "", kTopKeys, top);
  SweepSpec spec;
  spec.file = file;
  std::string stem = file.stem().string();
  std::replace_if(stem.begin(), stem.end(), [](char c) { return !name_character(c); }, '-');
  spec.name = root.text("name", stem);
  if (spec.name.empty() || !std::all_of(spec.name.begin(), spec.name.end(), name_character))
    root.fail("name", "got '" + spec.name + "'", "a name of letters, digits, '.', '_' and '-'");
  spec.description = root.text("description", "");
  root.require("base", "the base scenario file, relative to the sweep file");
  const std::string base = root.text("base", "");
  spec.base = fs::path(base).is_absolute() ? fs::path(base) : file.parent_path() / base;
  const Node* grid = root.get("grid");
  const Node* list = root.get("list");
  if (grid && list) root.fail("list", "both grid and list are given", "one of grid, list");
  if (!grid && !list) root.require("grid", "a grid (or a list) of cells");
  if (grid) spec.grid = read_grid(*grid, "grid");
  if (list) spec.list = read_list(*list, "list");
  if (spec.cell_count() > kMaxCells)
    root.fail(grid ? "grid" : "list", "more than 1000000 cells", "at most 1000000 cells");
  if (const Node* fixed = root.get("set")) spec.fixed = read_assignments(*fixed, "set");
  spec.derive = read_derive(root);
  spec.map = read_map(root, spec.varied_keys());
  const MapReader output(root.get("output"), "output", {"directory"}, root.where());
  spec.output_directory = output.text("directory", (fs::path("out") / "sweeps" / spec.name).string());
  if (spec.output_directory.empty()) output.fail("directory", "an empty path", "a directory");
  return spec;
}

SweepSpec load_sweep(const fs::path& file) {
  std::ifstream stream(file, std::ios::binary);
  if (!stream)
    throw ScenarioError({file.string(), 0, 0}, "", "cannot read the sweep file", "a readable YAML file");
  std::stringstream text;
  text << stream.rdbuf();
  return parse_sweep(text.str(), file);
}

}  // namespace wiper::sweep

#include "analysis/sweep/refinement.h"

#include <algorithm>
#include <map>
#include <set>
#include <utility>

#include "analysis/sweep/stability_map.h"
#include "core/parameter_error.h"
#include "scenario/scenario_error.h"

namespace wiper::sweep {

namespace {

using scenario::Node;
using scenario::ScenarioError;

bool parse_number(const Node& node, double& value) {
  if (node.kind != Node::Kind::kScalar || node.quoted) return false;
  try {
    std::size_t used = 0;
    value = std::stod(node.scalar, &used);
    return used == node.scalar.size();
  } catch (const std::exception&) {
    return false;
  }
}

Node scalar(double value, const scenario::SourceLocation& where) {
  Node node;
  node.kind = Node::Kind::kScalar;
  node.scalar = format_number(value);
  node.where = where;
  return node;
}

// The axis halved `levels` times. {from, to, count} is respaced exactly as the
// reader spaces it, so that its values are the fine grid's; a list gets its
// midpoints by linear interpolation, its own values kept as written.
Axis finer(const Axis& axis, int levels) {
  const long long split = 1LL << levels;
  const long long count = (static_cast<long long>(axis.values.size()) - 1) * split + 1;
  Axis fine = axis;
  if (axis.spacing) {
    fine.spacing = EvenSpacing{axis.spacing->from, axis.spacing->to, count};
    fine.values = evenly_spaced_values(*fine.spacing, axis.values.front().where);
    return fine;
  }
  fine.values.clear();
  for (std::size_t k = 0; k + 1 < axis.values.size(); ++k) {
    double a = 0, b = 0;
    parse_number(axis.values[k], a);
    parse_number(axis.values[k + 1], b);
    fine.values.push_back(axis.values[k]);
    for (long long r = 1; r < split; ++r)
      fine.values.push_back(scalar(a + (b - a) * static_cast<double>(r) / static_cast<double>(split),
                                   axis.values[k].where));
  }
  fine.values.push_back(axis.values.back());
  return fine;
}

bool mixed(const std::map<std::pair<int, int>, const RefinedCell*>& at, const Square& q) {
  const std::string& first = at.at({q.i, q.j})->simulated;
  for (const auto& corner : {std::pair{q.i + q.side, q.j}, std::pair{q.i, q.j + q.side},
                             std::pair{q.i + q.side, q.j + q.side}})
    if (at.at(corner)->simulated != first) return true;
  return false;
}

}  // namespace

RefinedGrid refined_grid(const SweepSpec& spec, int levels) {
  if (levels < 0 || levels > kMaxRefineLevels)
    throw ParameterError("--refine", std::to_string(levels), "an integer in [0, " + std::to_string(kMaxRefineLevels) + "]");
  const scenario::SourceLocation top{spec.file.string(), 1, 1};
  if (!spec.list.empty())
    throw ScenarioError(top, "list", "an adaptive sweep refines a grid", "a grid of the map's two axes");
  const scenario::SourceLocation where = spec.grid.empty() ? top : spec.grid.front().key_where;
  if (spec.grid.size() != 2)
    throw ScenarioError(where, "grid", "an adaptive sweep refines exactly two axes, got " + std::to_string(spec.grid.size()),
                        "a grid of the map's two axes (map.x, map.y)");
  const bool x_first = spec.grid[0].key == spec.map.x_key;
  if (!(x_first ? spec.grid[1].key == spec.map.y_key
                : spec.grid[0].key == spec.map.y_key && spec.grid[1].key == spec.map.x_key))
    throw ScenarioError(where, "map", "an adaptive sweep refines the map's axes", "map.x and map.y the grid's two axes");
  for (const Axis& axis : spec.grid) {
    double ignored = 0;
    if (axis.values.size() < 2)
      throw ScenarioError(axis.key_where, "grid." + axis.key, "a single value", "at least two values to refine between");
    for (const Node& value : axis.values)
      if (!parse_number(value, ignored))
        throw ScenarioError(value.where.line > 0 ? value.where : axis.key_where, "grid." + axis.key,
                            "got '" + flow_text(value) + "'", "numbers, to refine between");
  }
  RefinedGrid grid;
  grid.levels = levels;
  grid.x_first = x_first;
  grid.fine = spec;
  for (Axis& axis : grid.fine.grid) axis = finer(axis, levels);
  const Axis& x = grid.fine.grid[x_first ? 0 : 1];
  const Axis& y = grid.fine.grid[x_first ? 1 : 0];
  grid.coarse_nx = static_cast<int>(spec.grid[x_first ? 0 : 1].values.size());
  grid.coarse_ny = static_cast<int>(spec.grid[x_first ? 1 : 0].values.size());
  const long long cells = static_cast<long long>(x.values.size()) * static_cast<long long>(y.values.size());
  if (cells > 1000000)
    throw ParameterError("--refine", std::to_string(levels),
                         "at most 1000000 cells in the finest grid (this one has " + std::to_string(cells) + ")");
  grid.fine_nx = static_cast<int>(x.values.size());
  grid.fine_ny = static_cast<int>(y.values.size());
  return grid;
}

std::vector<PlannedCell> RefinedPlan::planned() const {
  std::vector<PlannedCell> out;
  out.reserve(cells.size());
  for (const RefinedCell& cell : cells) out.push_back(cell.planned);
  return out;
}

RefinedPlan walk_refinement(const RefinedGrid& grid, const RecordLookup& records, const LevelRunner& run) {
  RefinedPlan plan;
  std::map<int, RefinedCell> known;  // by fine index
  std::map<std::pair<int, int>, const RefinedCell*> at;
  std::vector<Square> squares;
  const int coarse = grid.step(0);
  for (int i = 0; i + 1 < grid.coarse_nx; ++i)
    for (int j = 0; j + 1 < grid.coarse_ny; ++j) squares.push_back({i * coarse, j * coarse, coarse, 0});
  const double tolerance = grid.fine.map.orbit_tolerance;
  for (int level = 0; level <= grid.levels; ++level) {
    std::set<std::pair<int, std::pair<int, int>>> corners;  // by fine index
    for (const Square& q : squares)
      for (const auto& [i, j] : {std::pair{q.i, q.j}, std::pair{q.i + q.side, q.j}, std::pair{q.i, q.j + q.side},
                                 std::pair{q.i + q.side, q.j + q.side}})
        if (!at.count({i, j})) corners.insert({grid.index(i, j), {i, j}});
    std::vector<int> indices;
    for (const auto& corner : corners) indices.push_back(corner.first);
    const std::vector<PlannedCell> planned = plan_cells(grid.fine, indices);
    std::vector<RefinedCell*> added;
    std::size_t k = 0;
    for (const auto& [index, ij] : corners) {
      RefinedCell& cell = known[index];
      cell = {planned[k++], level, ij.first, ij.second, ""};
      at[ij] = &cell;
      added.push_back(&cell);
    }
    plan.cells_per_level.push_back(static_cast<int>(planned.size()));
    plan.levels_planned = level + 1;
    plan.finest = squares;
    if (run) run(level, planned);
    for (RefinedCell* cell : added) {
      if (const std::optional<CellResult> record = records(cell->planned))
        cell->simulated = simulated_class(*record, tolerance);
      else
        plan.missing.push_back(cell->planned.index);
    }
    if (!plan.missing.empty() || level == grid.levels) {
      plan.walked_all = plan.missing.empty();
      break;
    }
    // Mixed squares, then every square that is mixed or has a mixed neighbour, halved.
    std::set<std::pair<int, int>> mixed_at;
    for (const Square& q : squares)
      if (mixed(at, q)) mixed_at.insert({q.i, q.j});
    std::vector<Square> next;
    for (const Square& q : squares) {
      bool refine = false;
      for (int di = -1; di <= 1 && !refine; ++di)
        for (int dj = -1; dj <= 1 && !refine; ++dj) refine = mixed_at.count({q.i + di * q.side, q.j + dj * q.side}) > 0;
      if (!refine) continue;
      const int half = q.side / 2;
      for (const auto& [di, dj] : {std::pair{0, 0}, std::pair{half, 0}, std::pair{0, half}, std::pair{half, half}})
        next.push_back({q.i + di, q.j + dj, half, level + 1});
    }
    std::sort(next.begin(), next.end());
    squares = std::move(next);
  }
  for (auto& [index, cell] : known) plan.cells.push_back(std::move(cell));
  return plan;
}

std::vector<Square> mixed_squares(const RefinedPlan& plan) {
  std::map<std::pair<int, int>, const RefinedCell*> at;
  for (const RefinedCell& cell : plan.cells) at[{cell.i, cell.j}] = &cell;
  std::vector<Square> out;
  for (const Square& q : plan.finest)
    if (mixed(at, q)) out.push_back(q);
  return out;
}

}  // namespace wiper::sweep

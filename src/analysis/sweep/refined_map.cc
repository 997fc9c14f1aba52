#include "analysis/sweep/refined_map.h"

#include <algorithm>
#include <set>

#include "core/parameter_error.h"
#include "report/atomic_file.h"
#include "report/csv_table.h"
#include "report/gnuplot_figure.h"

namespace wiper::sweep {

namespace fs = std::filesystem;

namespace {

const Axis& x_axis(const RefinedGrid& grid) { return grid.fine.grid[grid.x_first ? 0 : 1]; }
const Axis& y_axis(const RefinedGrid& grid) { return grid.fine.grid[grid.x_first ? 1 : 0]; }

double number(const Axis& axis, int k) { return std::stod(axis.values[static_cast<std::size_t>(k)].scalar); }

// The box a point at lattice k stands for along an axis: half the way to the
// points `step` away on either side (mirrored at the ends).
std::pair<double, double> extent(const Axis& axis, int k, int step) {
  const int last = static_cast<int>(axis.values.size()) - 1;
  const double here = number(axis, k);
  const double below = k - step >= 0 ? number(axis, k - step) : 2 * here - number(axis, std::min(k + step, last));
  const double above = k + step <= last ? number(axis, k + step) : 2 * here - number(axis, std::max(k - step, 0));
  return {0.5 * (below + here), 0.5 * (here + above)};
}

struct Fill {
  const char* simulated;
  const char* colour;
};
const Fill kFills[] = {{"on-orbit", "#1a7f37"}, {"other-orbit", "#b58900"}, {"not-settled", "#6c71c4"},
                       {"lost", "#dc322f"},     {"fault", "#f4a6a4"},       {"crashed", "#000000"},
                       {"refused", "#c8c8c8"}};

}  // namespace

std::string boundary_csv(const RefinedGrid& grid, const std::vector<Square>& boundary) {
  report::CsvTable table({"i", "j", "side", "x_low", "x_high", "y_low", "y_high"});
  const Axis& x = x_axis(grid);
  const Axis& y = y_axis(grid);
  for (const Square& q : boundary) {
    auto& row = table.add_row();
    row.add(q.i).add(q.j).add(q.side);
    row.add(x.values[static_cast<std::size_t>(q.i)].scalar).add(x.values[static_cast<std::size_t>(q.i + q.side)].scalar);
    row.add(y.values[static_cast<std::size_t>(q.j)].scalar).add(y.values[static_cast<std::size_t>(q.j + q.side)].scalar);
  }
  return table.to_string();
}

std::vector<std::string> write_refined_map(const RefinedGrid& grid, const RefinedPlan& plan,
                                           const std::vector<Square>& boundary, const fs::path& out_dir, bool draw) {
  const Axis& x = x_axis(grid);
  const Axis& y = y_axis(grid);
  // Coarse first: gnuplot draws in file order, so finer boxes cover coarser ones.
  std::vector<const RefinedCell*> order;
  for (const RefinedCell& cell : plan.cells) order.push_back(&cell);
  std::stable_sort(order.begin(), order.end(),
                   [](const RefinedCell* a, const RefinedCell* b) { return a->level < b->level; });
  report::CsvTable table({"index", "level", "x", "y", "x_low", "x_high", "y_low", "y_high", "simulated"});
  std::set<std::string> present;
  for (const RefinedCell* cell : order) {
    const int step = grid.step(cell->level);
    const auto [x_low, x_high] = extent(x, cell->i, step);
    const auto [y_low, y_high] = extent(y, cell->j, step);
    auto& row = table.add_row();
    row.add(cell->planned.index).add(cell->level).add(x.values[static_cast<std::size_t>(cell->i)].scalar);
    row.add(y.values[static_cast<std::size_t>(cell->j)].scalar).add(x_low).add(x_high).add(y_low).add(y_high);
    row.add(cell->simulated.empty() ? "missing" : cell->simulated);
    present.insert(cell->simulated);
  }
  report::write_file_atomically(out_dir / "refinement.csv", table.to_string());
  report::write_file_atomically(out_dir / "boundary.csv", boundary_csv(grid, boundary));
  std::vector<std::string> files = {"refinement.csv", "boundary.csv"};
  if (!draw || plan.cells.empty()) return files;

  std::string command = "plot ";
  bool first = true;
  for (const Fill& fill : kFills) {
    if (!present.count(fill.simulated)) continue;
    command.append(first ? "" : ", \\\n     ");
    command.append("'refinement.csv' skip 1 using 3:(strcol(9) eq '").append(fill.simulated);
    command.append("' ? $4 : 1/0):5:6:7:8 with boxxyerror fs solid 0.85 border lc rgb '#ffffff' lw 0.3 lc rgb '");
    command.append(fill.colour).append("' title '").append(fill.simulated).append("'");
    first = false;
  }
  if (!boundary.empty()) {
    command.append(", \\\n     'boundary.csv' skip 1 using (($4+$5)/2):(($6+$7)/2) with points pt 7 ps 0.25 "
                   "lc rgb '#000000' title 'boundary (mixed squares, finest level)'");
  }
  report::GnuplotFigure figure;
  figure.title = grid.fine.name + ": refined " + std::to_string(grid.levels) + " levels, " +
                 std::to_string(plan.cells.size()) + " of " + std::to_string(grid.fine_cells()) + " cells";
  figure.x_label = x.key;
  figure.y_label = y.key;
  figure.settings = {"set style fill solid", "set key outside right"};
  figure.width_px = 1100;
  figure.plot_command = command;
  report::render_figure(figure, out_dir, "refined_map");
  for (const char* name : {"refined_map.gp", "refined_map.png", "refined_map.svg"}) files.emplace_back(name);
  return files;
}

}  // namespace wiper::sweep

#include "analysis/sweep/stability_map.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/units.h"
#include "report/atomic_file.h"
#include "report/csv_table.h"
#include "report/gnuplot_figure.h"

namespace wiper::sweep {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kBisections = 20;

double number_or_nan(const std::string& text) {
  try {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    return used == text.size() ? value : NAN;
  } catch (const std::exception&) {
    return NAN;
  }
}

std::string value_of(const KeyValues& values, const std::string& key) {
  for (const auto& [k, text] : values)
    if (k == key) return text;
  return "";
}

double relative_error(double value, double reference) { return std::abs(value / reference - 1.0); }

// Bisects the flag `holds` between y_false and y_true.
template <typename Flag>
double edge(Flag holds, double y_false, double y_true) {
  for (int i = 0; i < kBisections; ++i) {
    const double middle = 0.5 * (y_false + y_true);
    (holds(middle) ? y_true : y_false) = middle;
  }
  return 0.5 * (y_false + y_true);
}

std::string axis_label(const std::string& key) {
  if (key == "plant.theta_deg") return "theta [deg]";
  if (key == "controller.parameters.amplitude_deg") return "A [deg]";
  if (key == "plant.restitution") return "e";
  return key;
}

// A plot line: a series of points, a blank line where the series breaks.
std::string series_csv(const std::vector<std::pair<double, double>>& points) {
  std::string text;
  for (const auto& [x, y] : points) {
    if (std::isnan(y)) text.append("\n");
    else text.append(format_number(x)).append(",").append(format_number(y)).append("\n");
  }
  return text;
}

// The pivot separation as the title states it: per cell when derived.
std::string derive_text(const Derivations& derive, double pivot_separation_m) {
  return derive.lever_exact_pivots ? std::string("2 r cos(theta)") : format_number(pivot_separation_m) + " m";
}

bool has_points(const std::vector<std::pair<double, double>>& points) {
  return std::any_of(points.begin(), points.end(), [](const auto& p) { return !std::isnan(p.second); });
}

struct Style {
  const char* simulated;
  const char* point;
  const char* title;
};
const Style kStyles[] = {{"on-orbit", "pt 7 ps 1.3 lc rgb '#1a7f37'", "simulated: on the orbit"},
                         {"other-orbit", "pt 9 ps 1.3 lc rgb '#b58900'", "simulated: settled elsewhere"},
                         {"not-settled", "pt 6 ps 1.2 lc rgb '#6c71c4'", "simulated: not settled"},
                         {"lost", "pt 2 ps 1.2 lc rgb '#dc322f'", "simulated: lost"},
                         {"fault", "pt 3 ps 1.2 lc rgb '#dc322f'", "simulated: controller fault"},
                         {"crashed", "pt 3 ps 1.2 lc rgb '#000000'", "simulated: crashed"},
                         {"refused", "pt 1 ps 0.8 lc rgb '#909090'", "no orbit (cell refused)"}};

// The plan holds every cell of a sweep by index, or (an adaptive sweep) some
// of its fine grid's, sorted by index.
const PlannedCell& planned_cell(const std::vector<PlannedCell>& plan, int index) {
  const auto at = static_cast<std::size_t>(index);
  if (at < plan.size() && plan[at].index == index) return plan[at];
  return *std::lower_bound(plan.begin(), plan.end(), index,
                           [](const PlannedCell& cell, int i) { return cell.index < i; });
}

}  // namespace

std::string simulated_class(const CellResult& c, double tolerance) {
  OrbitFigures recorded;
  for (int edge = 0; edge < 2; ++edge) {
    recorded.flight_after_s[edge] = c.steady.predicted_flight_after_s[edge];
    recorded.position_m[edge] = c.steady.predicted_position_m[edge];
    recorded.phase_rad[edge] = c.steady.predicted_phase_rad[edge];
  }
  return simulated_class(c, recorded, tolerance);
}

std::string simulated_class(const CellResult& c, const OrbitFigures& orbit, double tolerance) {
  if (c.verdict == "completed") return "not-settled";
  if (c.verdict != "stabilised") return c.verdict;
  const runner::SteadyState& s = c.steady;
  // Every 1:1 locked motion has the forced period's flights: the orbit is
  // told apart by where (R*) and when (phi*) the impacts happen too.
  bool predicted = false, on_orbit = true;
  const auto check = [&](double value, double reference, double allowed, bool angle) {
    if (!std::isfinite(reference)) return;
    predicted = true;
    double error = value - reference;
    if (angle) error = std::remainder(error, 2.0 * kPi);
    if (!angle) error = relative_error(value, reference);
    if (!(std::abs(error) <= allowed)) on_orbit = false;
  };
  for (int edge = 0; edge < 2; ++edge) {
    check(s.flight_after_mean_s[edge], orbit.flight_after_s[edge], tolerance, false);
    check(s.position_mean_m[edge], orbit.position_m[edge], tolerance, false);
    check(s.phase_mean_rad[edge], orbit.phase_rad[edge], 2.0 * kPi * tolerance, true);
  }
  if (!predicted) check(s.flight_mean_s, s.predicted_flight_s, tolerance, false);
  return on_orbit ? "on-orbit" : "other-orbit";
}

std::vector<MapCell> map_cells(const SweepSpec& spec, const std::vector<PlannedCell>& plan,
                               const std::vector<CellResult>& cells) {
  std::vector<MapCell> out;
  for (const CellResult& c : cells) {
    MapCell cell;
    cell.index = c.index;
    cell.x = number_or_nan(value_of(c.values, spec.map.x_key));
    cell.y = number_or_nan(value_of(c.values, spec.map.y_key));
    cell.simulated = simulated_class(c, spec.map.orbit_tolerance);
    if (spec.map.analytic != AnalyticRegion::kNone) {
      if (const auto point = orbit_point(planned_cell(plan, c.index).scenario)) {
        cell.has_prediction = true;
        cell.analytic = predict(spec.map, *point);
        // The exact model's orbit is not B~'s (its impacts are elsewhere when
        // the pivots are apart): on the orbit means on the exact one then.
        if (cell.analytic.orbit) cell.simulated = simulated_class(c, *cell.analytic.orbit, spec.map.orbit_tolerance);
        cell.agrees = (cell.simulated == "on-orbit") == cell.analytic.stable;
      }
    }
    out.push_back(cell);
  }
  return out;
}

json agreement_summary(const std::vector<MapCell>& cells) {
  int compared = 0, agree = 0;
  std::map<std::string, int> by_kind;
  json disagreements = json::array();
  for (const MapCell& c : cells) {
    if (!c.has_prediction) continue;
    ++compared;
    if (c.agrees) {
      ++agree;
      continue;
    }
    const std::string analytic = c.analytic.stable ? "stable" : c.analytic.exists ? "unstable" : "no orbit";
    ++by_kind["analytic " + analytic + ", simulated " + c.simulated];
    disagreements.push_back({{"index", c.index},
                             {"x", c.x},
                             {"y", c.y},
                             {"analytic", analytic},
                             {"spectral_radius", std::isfinite(c.analytic.spectral_radius)
                                                     ? json(c.analytic.spectral_radius)
                                                     : json(nullptr)},
                             {"simulated", c.simulated}});
  }
  return {{"compared", compared},
          {"agree", agree},
          {"fraction", compared ? static_cast<double>(agree) / compared : 0.0},
          {"disagreements_by_kind", by_kind},
          {"disagreements", disagreements}};
}

std::vector<RegionColumn> analytic_region(const MapSpec& map, const OrbitPoint& base, double x0, double x1,
                                          double y0, double y1, int columns, int rows, const Derivations& derive) {
  std::vector<RegionColumn> region;
  for (int i = 0; i < columns; ++i) {
    RegionColumn column;
    column.x = columns == 1 ? x0 : x0 + (x1 - x0) * i / (columns - 1);
    OrbitPoint point = base;
    set_axis_value(point, map.x_key, column.x);
    const auto at = [&](double y) {
      OrbitPoint p = point;
      set_axis_value(p, map.y_key, y);
      // B~'s verdict does not depend on the frequency or the geometry; the exact one does.
      if (map.model == AnalyticModel::kPlanar) p = follow_derivations(derive, map, p);
      return predict(map, p);
    };
    const auto stable = [&](double y) { return at(y).stable; };
    const auto exists = [&](double y) { return at(y).exists; };
    double previous_y = y0;
    AnalyticPrediction previous = at(y0);
    if (previous.exists) column.existence = y0;
    double opened = previous.stable ? y0 : NAN;
    for (int j = 1; j < rows; ++j) {
      const double y = y0 + (y1 - y0) * j / (rows - 1);
      const AnalyticPrediction now = at(y);
      if (now.exists && std::isnan(column.existence)) column.existence = edge(exists, previous_y, y);
      if (now.stable && !previous.stable) opened = edge(stable, previous_y, y);
      if (!now.stable && previous.stable) column.stable.emplace_back(opened, edge(stable, y, previous_y));
      previous_y = y;
      previous = now;
    }
    if (previous.stable) column.stable.emplace_back(opened, y1);
    region.push_back(column);
  }
  return region;
}

std::vector<std::string> write_stability_map(const SweepSpec& spec, const std::vector<PlannedCell>& plan,
                                             const std::vector<MapCell>& cells, const fs::path& out_dir,
                                             bool draw) {
  std::vector<std::string> files;
  report::CsvTable table({"index", "x", "y", "simulated", "analytic_exists", "analytic_spectral_radius",
                          "analytic_stable", "agrees"});
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  std::set<std::string> present;
  for (const MapCell& c : cells) {
    auto& row = table.add_row();
    row.add(c.index).add(c.x).add(c.y).add(c.simulated);
    if (c.has_prediction)
      row.add(c.analytic.exists ? "yes" : "no").add(c.analytic.spectral_radius).add(c.analytic.stable ? "yes" : "no")
          .add(c.agrees ? "yes" : "no");
    else
      row.add("").add(NAN).add("").add("");
    if (std::isfinite(c.x) && std::isfinite(c.y)) {
      x0 = std::min(x0, c.x), x1 = std::max(x1, c.x), y0 = std::min(y0, c.y), y1 = std::max(y1, c.y);
      present.insert(c.simulated);
    }
  }
  report::write_file_atomically(out_dir / "map.csv", table.to_string());
  files.push_back("map.csv");

  std::vector<std::string> plots;
  const bool region_drawable = spec.map.analytic != AnalyticRegion::kNone && is_orbit_axis(spec.map.x_key) &&
                               is_orbit_axis(spec.map.y_key) && spec.map.x_key != spec.map.y_key && x1 > x0 &&
                               y1 > y0 && !plan.empty();
  const std::optional<OrbitPoint> base = plan.empty() ? std::nullopt : orbit_point(plan.front().scenario);
  if (region_drawable && base) {
    // Period-two orbits solve the phase relation at every point: a coarser grid.
    const bool period_two = spec.map.analytic == AnalyticRegion::kPeriodTwo;
    // The exact model solves Newton's method at every point: coarser still.
    const bool exact = spec.map.model == AnalyticModel::kPlanar;
    const int columns = exact ? (period_two ? 49 : 81) : (period_two ? 61 : 121);
    const int rows = exact ? (period_two ? 73 : 97) : (period_two ? 91 : 181);
    const auto region = analytic_region(spec.map, *base, x0, x1, y0, y1, columns, rows, spec.derive);
    std::vector<std::pair<double, double>> lower, upper, extra, existence;
    for (const RegionColumn& column : region) {
      // An interval cut by the plot's border has no edge there: no line along the border.
      const bool none = column.stable.empty();
      lower.emplace_back(column.x, none || column.stable.front().first <= y0 ? NAN : column.stable.front().first);
      upper.emplace_back(column.x, none || column.stable.front().second >= y1 ? NAN : column.stable.front().second);
      for (std::size_t k = 1; k < column.stable.size(); ++k) {
        extra.emplace_back(column.x, column.stable[k].first);
        extra.emplace_back(column.x, column.stable[k].second);
      }
      existence.emplace_back(column.x, column.existence);
    }
    const std::pair<const char*, const std::vector<std::pair<double, double>>*> series[] = {
        {"region_lower.csv", &lower}, {"region_upper.csv", &upper},
        {"region_extra.csv", &extra}, {"region_existence.csv", &existence}};
    for (const auto& [name, points] : series) {
      report::write_file_atomically(out_dir / name, series_csv(*points));
      files.emplace_back(name);
    }
    if (has_points(lower)) {
      plots.emplace_back("'region_lower.csv' using 1:2 with lines lw 2 lc rgb 'black' title 'analytic: stable region'");
      plots.emplace_back("'region_upper.csv' using 1:2 with lines lw 2 lc rgb 'black' notitle");
    }
    if (has_points(extra))
      plots.emplace_back("'region_extra.csv' using 1:2 with points pt 7 ps 0.3 lc rgb 'black' notitle");
    if (has_points(existence))
      plots.emplace_back(
          "'region_existence.csv' using 1:2 with lines dt 3 lw 1.5 lc rgb 'black' title 'analytic: orbit exists above'");
  }
  for (const Style& style : kStyles) {
    if (!present.count(style.simulated)) continue;
    std::string plot = "'map.csv' skip 1 using 2:(strcol(4) eq '";
    plot.append(style.simulated).append("' ? $3 : 1/0) with points ").append(style.point);
    plot.append(" title '").append(style.title).append("'");
    plots.push_back(plot);
  }
  if (!draw || plots.empty() || !(x1 >= x0) || !(y1 >= y0)) return files;

  report::GnuplotFigure figure;
  figure.title = spec.name;
  if (spec.map.analytic != AnalyticRegion::kNone) {
    figure.title.append(": (n, m) = (").append(std::to_string(spec.map.n)).append(", ");
    figure.title.append(std::to_string(spec.map.m));
    if (spec.map.model == AnalyticModel::kPlanar && base) {
      figure.title.append(") over the exact planar model's region (r = ").append(format_number(base->puck_radius_m));
      figure.title.append(" m, d = ").append(derive_text(spec.derive, base->pivot_separation_m)).append(")");
    } else {
      figure.title.append(") over the analytic region of B~ (6.60)");
    }
  }
  figure.x_label = axis_label(spec.map.x_key);
  figure.y_label = axis_label(spec.map.y_key);
  const double dx = x1 > x0 ? 0.04 * (x1 - x0) : 1, dy = y1 > y0 ? 0.04 * (y1 - y0) : 1;
  std::string xrange = "set xrange [", yrange = "set yrange [";
  xrange.append(format_number(x0 - dx)).append(":").append(format_number(x1 + dx)).append("]");
  yrange.append(format_number(y0 - dy)).append(":").append(format_number(y1 + dy)).append("]");
  figure.settings = {xrange, yrange};
  figure.width_px = 1100;
  std::string command = "plot ";
  for (std::size_t i = 0; i < plots.size(); ++i) command.append(i ? ", \\\n     " : "").append(plots[i]);
  figure.plot_command = command;
  report::render_figure(figure, out_dir, "stability_map");
  for (const char* name : {"stability_map.gp", "stability_map.png", "stability_map.svg"}) files.emplace_back(name);
  return files;
}

}  // namespace wiper::sweep

#pragma once
// A sweep file (docs/sweeps.md): a base scenario and the cells to run from it,
// either a grid (the product of per-key value lists) or an explicit list, plus
// overrides applied to every cell, per-cell derived values, the stability map
// to draw and the output directory. Read strictly, like a scenario: an unknown
// key is refused at file:line:column with the nearest valid key.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scenario/tree.h"

namespace wiper::sweep {

// One scenario key set to one value, remembered where the sweep file gave it.
struct Assignment {
  std::string key;              // a scenario key path, e.g. plant.theta_deg
  scenario::Node value;         // as parsed (scalar, sequence or map)
  scenario::SourceLocation key_where;
  std::string value_text() const;  // the value as flow YAML ("40", "[0, 0.5]", "{a: 1}")
};

// {from, to, count}: an axis of evenly spaced values, both ends included.
struct EvenSpacing {
  double from = 0, to = 0;
  long long count = 1;
};

// A grid axis: one key and its values, in order.
struct Axis {
  std::string key;
  std::vector<scenario::Node> values;
  scenario::SourceLocation key_where;
  std::optional<EvenSpacing> spacing;  // set when the file gave {from, to, count}
};

// The values of {from, to, count}, as the sweep file's reader makes them: a
// finer grid over the same range holds the coarser one's values bit for bit.
std::vector<scenario::Node> evenly_spaced_values(const EvenSpacing& spacing, const scenario::SourceLocation& where);

// Values computed per cell from the cell's own scenario (cell_derivations.h).
struct Derivations {
  // Sets controller.parameters.omega_radps so that the period-one orbit's
  // impacts lie this far from the wedge's vertex (6.57), as the thesis's
  // experiments did (R* near 0.7 m); 0 leaves omega alone.
  double omega_for_impact_distance_m = 0;
  // Replaces initial with a throw from the apex of the period-one orbit's
  // flight, and sets the sinusoid's phase so that the arms meet it (6.58):
  // the physics plant's way of starting on the orbit.
  bool throw_at_orbit_apex = false;
  double throw_speed_scale = 1.0;  // the throw's velocity times this (1: on the orbit)
  // Sets the sinusoid's phase_right_deg and phase_left_deg to the impact
  // phases (6.53) of the orbit the cell starts on (initial.orbit's n, m), so
  // that the arms are at rest position exactly at that orbit's impacts: the
  // only way a period-two orbit (Fig. 6.8) is forced at all.
  bool orbit_phases = false;
  // Sets plant.pivot_separation_m to 2 r cos(theta), r the puck's radius:
  // the geometry in which the map's lever about the virtual vertex is the
  // disc's own (docs/compare.md), so that a physics sweep can tell the
  // machine's offset pivots from everything else the map leaves out.
  bool lever_exact_pivots = false;
  scenario::SourceLocation where;  // the derive section, for errors
};

// Which analytic region a stability map draws beneath the cells.
enum class AnalyticRegion {
  kNone,
  kPeriodOne,  // Figs. 6.5 and 6.6: the (n, m) = (2m - 1, m) orbit of B~ (6.60)
  kPeriodTwo,  // Fig. 6.8: the (n, m) period-two orbit, rho from the phase relation (6.52)
};
const char* to_string(AnalyticRegion region);

// Whose verdict: the small-amplitude map B~ (6.60), or the exact planar model
// (5.1)-(5.2) driven by B~'s orbit's arm motions, at each cell's own geometry
// (pivot separation, puck radius, arm length) and frequency
// (analytic/planar_region.h).
enum class AnalyticModel {
  kMap,
  kPlanar,
};
const char* to_string(AnalyticModel model);

struct MapSpec {
  std::string x_key, y_key;  // scenario keys along the axes; default: the grid's first two
  AnalyticRegion analytic = AnalyticRegion::kNone;
  AnalyticModel model = AnalyticModel::kMap;
  int n = 1, m = 1;          // the orbit
  // A stabilised cell is on the analytic orbit when its flights and impact
  // positions are this close (relative) to the orbit's, and its impact phases
  // within 2 pi times this.
  double orbit_tolerance = 0.01;
};

struct SweepSpec {
  std::filesystem::path file;  // the sweep file as named
  std::string name, description;
  std::filesystem::path base;  // the base scenario, resolved against the sweep file's directory
  std::vector<Axis> grid;      // the product: the first axis varies slowest
  std::vector<std::vector<Assignment>> list;  // or explicit cells
  std::vector<Assignment> fixed;              // `set:`, before each cell's own values
  Derivations derive;
  MapSpec map;
  std::string output_directory;  // default out/sweeps/NAME

  int cell_count() const;
  // The keys that vary between cells: the grid's axes, or every key the list names, in order.
  std::vector<std::string> varied_keys() const;
};

// Reads and checks a sweep file (not the base scenario: cell_plan.h does
// that). Throws scenario::ScenarioError at the offending key or value.
SweepSpec load_sweep(const std::filesystem::path& file);
SweepSpec parse_sweep(const std::string& text, const std::filesystem::path& file);

// The value as flow YAML that parses back to the same node.
std::string flow_text(const scenario::Node& node);

}  // namespace wiper::sweep

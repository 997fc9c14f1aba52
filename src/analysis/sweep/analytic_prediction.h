#pragma once
// The analytic verdict a stability map draws beneath its cells: whether the
// map's (n, m) orbit exists at (theta, e, A) and whether every eigenvalue of
// its Jacobian lies inside the unit circle (Figs. 6.5, 6.6: period-one;
// Fig. 6.8: period-two, rho from (6.52)). By default the orbit is the
// rotational map B~'s (6.60); with map.model: planar it is the exact planar
// model's (analytic/planar_region.h), driven by B~'s orbit's arm motions at the
// point's own geometry and frequency, found by Newton's method from B~'s fixed
// point ("exists" then means that Newton converged).

#include <cmath>
#include <optional>
#include <string>

#include "analysis/sweep/sweep_spec.h"
#include "scenario/scenario.h"

namespace wiper::sweep {

struct OrbitPoint {
  double theta_rad = 0, restitution = 0, g_mps2 = 0, amplitude_rad = 0;
  // What only the exact planar model sees: the arms' frequency and the geometry.
  double omega_radps = NAN;
  double pivot_separation_m = 0, puck_radius_m = 0, arm_length_m = 1.2;
};

// The analytic orbit's steady state, right edge first, in the units of a
// cell's record (runner/steady_state.h): flights after each edge's impact [s],
// the contact point's distance from the arm's pivot [m], the sinusoid's
// argument at the impact [rad, in [0, 2 pi)].
struct OrbitFigures {
  double flight_after_s[2] = {NAN, NAN};
  double position_m[2] = {NAN, NAN};
  double phase_rad[2] = {NAN, NAN};
};

struct AnalyticPrediction {
  bool exists = false;
  double spectral_radius = NAN;
  bool stable = false;
  // The exact orbit's figures (model planar): a cell is on the orbit when it
  // settles on these, not on B~'s (which the cell's record holds).
  std::optional<OrbitFigures> orbit = std::nullopt;
};

AnalyticPrediction predict(const MapSpec& map, const OrbitPoint& point);

// The point of a Wiper scenario with the sinusoidal controller, or nullopt.
std::optional<OrbitPoint> orbit_point(const scenario::Scenario& scenario);

// The point's frequency and pivots as the sweep's derivations would set them
// at its theta and A (cell_derivations.h): for points between the cells, where
// the exact model's region is drawn. Leaves the point alone when a derivation
// cannot be made there (no orbit).
OrbitPoint follow_derivations(const Derivations& derive, const MapSpec& map, OrbitPoint point);

// The axes a stability map can draw the analytic region along: the point's
// coordinate a scenario key sets, in the key's unit (deg for angles).
bool is_orbit_axis(const std::string& key);
void set_axis_value(OrbitPoint& point, const std::string& key, double value);

}  // namespace wiper::sweep

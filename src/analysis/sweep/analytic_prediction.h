#pragma once
// The analytic verdict a stability map draws beneath its cells: whether the
// map's (n, m) orbit of the rotational map B~ (6.60) exists at (theta, e, A)
// and whether every eigenvalue of its Jacobian lies inside the unit circle
// (Figs. 6.5, 6.6: period-one; Fig. 6.8: period-two, rho from (6.52)).

#include <optional>
#include <string>

#include "analysis/sweep/sweep_spec.h"
#include "scenario/scenario.h"

namespace wiper::sweep {

struct OrbitPoint {
  double theta_rad = 0, restitution = 0, g_mps2 = 0, amplitude_rad = 0;
};

struct AnalyticPrediction {
  bool exists = false;
  double spectral_radius = NAN;
  bool stable = false;
};

AnalyticPrediction predict(const MapSpec& map, const OrbitPoint& point);

// The point of a Wiper scenario with the sinusoidal controller, or nullopt.
std::optional<OrbitPoint> orbit_point(const scenario::Scenario& scenario);

// The axes a stability map can draw the analytic region along: the point's
// coordinate a scenario key sets, in the key's unit (deg for angles).
bool is_orbit_axis(const std::string& key);
void set_axis_value(OrbitPoint& point, const std::string& key, double value);

}  // namespace wiper::sweep

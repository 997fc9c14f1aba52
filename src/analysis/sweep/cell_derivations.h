#pragma once
// Values a sweep computes per cell from the cell's own scenario (the sweep
// file's `derive:` section), so that a grid over theta and A starts every
// cell on its own orbit:
//   omega_for_impact_distance_m  omega from (6.57), m from the sinusoid's
//                                parameters: R* cos(theta) = D, i.e.
//                                omega = (2m-1) pi sqrt((1+alpha^2) g cos(theta) / (4 alpha^2 D));
//   throw_at_orbit_apex          the puck thrown from the apex of the period-one
//                                orbit's right-to-left flight (its centre wedge,
//                                analytic/planar_projection.h), the sinusoid's
//                                phase_rad set so that the arms are where the
//                                orbit has them then (6.58).

#include <string>
#include <utility>
#include <vector>

#include "analysis/sweep/sweep_spec.h"
#include "scenario/scenario.h"

namespace wiper::sweep {

using KeyValues = std::vector<std::pair<std::string, std::string>>;  // key path, value as YAML

// The scenario assignments the derivations make for `scenario` (empty when
// nothing is derived). Throws ParameterError when they cannot be made: the
// orbit does not exist at the cell's amplitude (below the minimum of (6.58)),
// or the scenario is not a Wiper with a sinusoidal controller.
KeyValues derived_values(const Derivations& derive, const scenario::Scenario& scenario);

// (6.57) solved for omega: the frequency at which the (2m-1, m) period-one
// orbit's impacts lie `distance_m` from the vertex.
double omega_for_impact_distance(double theta_rad, double g_mps2, int m, double distance_m);

}  // namespace wiper::sweep

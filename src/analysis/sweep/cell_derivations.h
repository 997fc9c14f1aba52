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
//                                orbit has them then (6.58);
//   orbit_phases                 the sinusoid's phase_right_deg / phase_left_deg,
//                                the impact phases (6.53) of the cell's
//                                initial.orbit, e.g. the (2, 1) period-two of
//                                Fig. 6.8; omega_for_impact_distance_m then puts
//                                that orbit's impacts at the distance, from (6.51);
//   lever_exact_pivots           plant.pivot_separation_m = 2 r cos(theta), where
//                                the map's lever is the puck's (docs/compare.md).

#include <string>
#include <utility>
#include <vector>

#include "analysis/sweep/sweep_spec.h"
#include "analytic/wedge_orbits.h"
#include "scenario/scenario.h"

namespace wiper::sweep {

using KeyValues = std::vector<std::pair<std::string, std::string>>;  // key path, value as YAML

// The scenario assignments the derivations make for `scenario` (empty when
// nothing is derived). Throws ParameterError when they cannot be made: the
// orbit does not exist at the cell's amplitude (below the minimum of (6.58)),
// or the scenario is not a Wiper with a sinusoidal controller. Throws
// scenario::ScenarioError at the derive section when orbit_phases is asked of
// a cell that does not start on an orbit (the sweep file's fault).
KeyValues derived_values(const Derivations& derive, const scenario::Scenario& scenario);

// (6.57) solved for omega: the frequency at which the (2m-1, m) period-one
// orbit's impacts lie `distance_m` from the vertex.
double omega_for_impact_distance(double theta_rad, double g_mps2, int m, double distance_m);
// The same for any (n, m) orbit of B~: its R scales as 1 / omega^2 (6.51).
double omega_for_impact_distance(const analytic::WedgeModel& model, analytic::OrbitLabel label,
                                 double amplitude_rad, double distance_m);

}  // namespace wiper::sweep

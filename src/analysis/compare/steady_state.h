#pragma once
// The physics run's steady state (its last quarter of impacts) against the
// fixed point of the orbit the sinusoid aims at (Section 6.5): flight time
// (2m - 1) pi / omega (6.44), contact distance from the pivot (from R* (6.57)),
// impact phases phi_r (6.58) and phi_l = phi_r + (2m - 1) pi, and the
// post-impact map state (Vr*, Vn*, R*) (6.48)-(6.51).

#include <optional>
#include <vector>

#include "analysis/compare/compare_setup.h"
#include "analytic/planar_model.h"
#include "physics/refining_world.h"

namespace wiper::compare {

struct EdgeSteadyState {
  int impacts = 0;
  double contact_mean_m = NAN, contact_std_m = NAN;  // distance from the pivot along the arm
  double phase_mean_rad = NAN, phase_std_rad = NAN;  // omega t + phi0, in [0, 2 pi)
  double Vr_mean = NAN, Vn_mean = NAN, R_mean = NAN; // post-impact, planar_projection.h [m/s, m/s, m]
};

struct SteadyState {
  int first_k = 0, impacts = 0;  // impacts first_k.. (from 1) are the window
  double flight_mean_s = NAN, flight_std_s = NAN;
  EdgeSteadyState edge[2];
  // The orbit's (NAN without one).
  double predicted_flight_s = NAN, predicted_contact_m = NAN;
  double predicted_phase_rad[2] = {NAN, NAN};
  double predicted_Vr = NAN, predicted_Vn = NAN, predicted_R = NAN;
};

// Needs 8 impacts or more (std::nullopt otherwise).
std::optional<SteadyState> steady_state(const std::vector<ImpactRecord>& records,
                                        const analytic::PlanarModel& model,
                                        const std::optional<SinusoidOrbit>& orbit);

}  // namespace wiper::compare

#pragma once
// Periodic orbits of the wedge-billiard (Sections 6.3-6.5): closed-form fixed
// points of the maps of wedge_map.h.
//
// Orbit labels follow Section 6.4: the puck hits the right and left edges in
// turn; n vibration periods pass between two impacts on the same edge (6.37),
// and the flight from the right edge to the left lasts (2m - 1) rho pi / omega
// (6.44). Period-one orbits have n = 2m - 1 and rho = 1.
//
// All edge speeds are intrinsic: positive pushes into the wedge. The thesis
// counts edge velocity counter-clockwise (6.24), which flips the left edge's
// sign; docs/theory-notes.md has the translation.

#include <optional>

#include "analytic/wedge_model.h"

namespace wiper::analytic {

// (6.10)-(6.12): the period-one orbit of the unactuated wedge at energy E.
struct UnactuatedPeriodOne {
  double Vn = 0, R = 0, flight_time_s = 0;
  double edge_speed = 0;  // (6.9): the scaled edge speed S_dot that sustains it when e < 1
};
UnactuatedPeriodOne unactuated_period_one(const WedgeModel& model, double energy);

// (6.27)-(6.30) with (6.24): the period-two orbit through normal velocities
// (Vn after a right impact, Vn after a left impact), theta != 45 deg.
struct UnactuatedPeriodTwo {
  double Vn_right = 0, Vn_left = 0;  // post-impact |V_n| after each edge
  double Vr_right = 0, Vr_left = 0;  // (6.27) / (6.21)
  double R = 0;                      // (6.28)
  double energy_right = 0, energy_left = 0;            // (6.29)
  double flight_right_s = 0, flight_left_s = 0;        // (6.30)
  double edge_speed_right = 0, edge_speed_left = 0;    // (6.24), intrinsic
};
UnactuatedPeriodTwo unactuated_period_two(const WedgeModel& model, double Vn_right,
                                          double Vn_left);

struct OrbitLabel {
  int n = 1;  // impacts on one edge are n periods apart (6.37)
  int m = 1;  // right-to-left flight is (2m - 1) rho half-periods (6.44)
  bool is_period_one() const { return n == 2 * m - 1; }
  void validate() const;  // 1 <= m <= n
};

// (6.46)-(6.51): the kinematics of the (n, m, rho) orbit at frequency omega.
// Independent of the actuation: it fixes the edge speeds that the actuation
// must supply at the impacts.
struct OrbitKinematics {
  OrbitLabel label;
  double omega_radps = 0, rho = 1;
  double Vn_right = 0, Vn_left = 0;              // (6.48), (6.49)
  double Vr_right = 0, Vr_left = 0;              // (6.50)
  double R = 0;                                  // (6.51)
  double energy_right = 0, energy_left = 0;      // (6.46), (6.47)
  double flight_right_s = 0, flight_left_s = 0;  // (6.44), (6.37)
  double edge_speed_right = 0, edge_speed_left = 0;  // (6.24), intrinsic, scaled
};
OrbitKinematics orbit_kinematics(const WedgeModel& model, OrbitLabel label, double omega_radps,
                                 double rho = 1.0);

enum class Actuation {
  kLinear,      // edges translate along their normals: map B (6.3)
  kRotational,  // edges rotate about the vertex: map B~ (6.60)
};
const char* to_string(Actuation actuation);

// A sinusoidal orbit: its kinematics and the impact phases phi = omega t at the
// right and left impacts, on the decelerating branch (the edge decelerates into
// the wedge at impact). The edges' intrinsic motions that realise it are, as in
// (6.62) with one offset per edge so that mu = 0 at each impact,
//   right:  A (sin(omega t) - sin(phi_right)),
//   left:  -A (sin(omega t) - sin(phi_left)).
struct SinusoidalOrbit {
  Actuation actuation = Actuation::kRotational;
  double amplitude = 0;  // rad for rotational, m for linear
  OrbitKinematics kinematics;
  double phase_right_rad = 0, phase_left_rad = 0;
};

// The (n, m) orbit under sinusoidal actuation. Period-one orbits take rho = 1
// and their phase from (6.58) (rotational) or its linear counterpart. Period-two
// orbits take rho from the phase relation (6.52), solved on the decelerating
// branches (the root nearest rho = 1), unless `rho` is given; then the phase
// relation is checked. The relation is solved with its arccos continued across
// the domain edge (a root within one sample of the edge is still bracketed) and
// each root is checked against the true relation. Throws ParameterError when the orbit does not exist:
// an amplitude below the physical minimum (the arccos argument of (6.53)/(6.58)
// above 1), or no rho satisfying the phase relation.
SinusoidalOrbit sinusoidal_orbit(const WedgeModel& model, Actuation actuation, OrbitLabel label,
                                 double amplitude, double omega_radps,
                                 std::optional<double> rho = std::nullopt);

// The physical minimum amplitude of the (n, m, rho) orbit, where the larger
// arccos argument of (6.53) (rotational) or of its linear form reaches 1; for a
// period-one orbit (rho = 1) that of (6.58).
double minimum_amplitude(const WedgeModel& model, Actuation actuation, OrbitLabel label,
                         double omega_radps, double rho = 1.0);

// The existence limit of an orbit whose rho comes from the phase relation
// (6.52): the smallest amplitude at which the relation has a root on the
// decelerating branches. For each rho the cosines scale as 1 / A, so the
// smallest amplitude A(rho) that satisfies the relation is a 1D root in 1 / A
// whose bracket includes the domain's edge A_edge(rho) (where the larger cosine
// is 1); the limit is the minimum of A(rho) over rho, at the edge or at a fold
// of two roots. nullopt when no rho admits any amplitude.
struct ExistenceLimit {
  double amplitude = 0;  // rad or m
  double rho = 1;
};
std::optional<ExistenceLimit> phase_relation_existence_limit(const WedgeModel& model,
                                                             Actuation actuation, OrbitLabel label,
                                                             double omega_radps);

// The impact states of a sinusoidal orbit, right impact first (at t = phi_right / omega).
WedgeMapState orbit_state_right(const SinusoidalOrbit& orbit);
WedgeMapState orbit_state_left(const SinusoidalOrbit& orbit);

}  // namespace wiper::analytic

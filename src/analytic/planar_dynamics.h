#pragma once
// Event-driven dynamics of the exact planar model (planar_model.h): from a
// post-impact (or free) state, the ballistic flight (5.1) until the puck's
// surface first meets one of the moving arms, then Newton's law (5.2) at the
// contact point with the arm's local velocity. The arms have infinite mass (the
// impact does not change their motion) and the contact is frictionless (the
// tangential velocity is kept).
//
// The gap to arm e is the signed distance from the puck's surface to the arm's
// line, h_e(t) = (p(t) - P_e) . n_e(t) - r, positive inside the wedge; its exact
// derivative is the relative normal velocity (v - u(c)) . n_e, with u(c) the
// arm's velocity at the contact point c = p - r n_e. The next event is the
// earliest zero of h over both arms (first_crossing, root_finding.h); it is an
// impact only if c lies on the arm (0 <= (c - P_e) . d_e <= L). Crossing an
// arm's line anywhere else means the puck leaves the wedge: below the pivot (the
// gap between the pivots, or below the vertex) or beyond the tip (over the arm's
// end). A puck at the pivot or tip corner is counted as lost: the arms are
// treated as lines without end caps.

#include <string>
#include <vector>

#include "analytic/planar_model.h"
#include "analytic/root_finding.h"

namespace wiper::analytic {

enum class PlanarStatus {
  kImpact,    // an impact on an arm's face; `state` is the post-impact state
  kGrazing,   // the puck touches an arm's line tangentially (zero relative normal velocity)
  kSticking,  // at the start the puck is on an arm and does not leave it (e.g. e = 0)
  kLost,      // no impact: the puck leaves the wedge or falls away; see `reason`
};
const char* to_string(PlanarStatus status);

struct PlanarEvent {
  PlanarStatus status = PlanarStatus::kLost;
  Edge edge = Edge::kRight;  // the arm hit, grazed or stuck on (for kLost, the line crossed)
  // After the impact (kImpact); at the event otherwise (unchanged velocity); for
  // kSticking the start state.
  PlanarState state;
  Eigen::Vector2d velocity_before = Eigen::Vector2d::Zero();  // pre-impact velocity
  std::string reason;  // human-readable, for every status
};

struct PlanarSearch {
  double time_tolerance_s = 1e-13;  // Brent's tolerance on the impact instant
  double gap_tolerance_m = 1e-12;   // |h| at a minimum below this is a graze
  // No search runs longer than this, whatever the flight (a guard against
  // absurd throws; a real flight is bounded by its fall below the arms).
  double max_horizon_s = 1000.0;
  // Samples of the gap per flight time scale, on top of the motions' own step.
  double samples_per_flight = 32.0;
  // A start more than this behind an arm's line is outside the wedge.
  double start_tolerance_m = 1e-9;
};

// The gap h_e and its exact time derivative at time t along the flight from `start`.
GapSample edge_gap(const PlanarModel& model, const EdgeMotions& motions, Edge edge,
                   const PlanarState& start, double t_s);

// Newton's law (5.2) at the contact point of `pose`: the normal velocity
// relative to the arm is reversed and scaled by e, the tangential one is kept.
Eigen::Vector2d impact_velocity(const PlanarModel& model, const EdgePose& pose,
                                const Eigen::Vector2d& position,
                                const Eigen::Vector2d& velocity_before);

// The next event after `state` (which must lie inside the wedge). Never loops
// without bound: the search ends at the instant the puck's centre falls below
// every arm (y < -(L + r)), or at search.max_horizon_s.
PlanarEvent next_impact(const PlanarModel& model, const EdgeMotions& motions,
                        const PlanarState& state, const PlanarSearch& search = {});

// Up to `count` successive impacts from `start`. Stops at the first event that
// is not an impact, which is then the last element.
std::vector<PlanarEvent> run_impacts(const PlanarModel& model, const EdgeMotions& motions,
                                     const PlanarState& start, int count,
                                     const PlanarSearch& search = {});

}  // namespace wiper::analytic

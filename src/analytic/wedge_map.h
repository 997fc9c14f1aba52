#pragma once
// The wedge-billiard maps of Chapter 6, under the small-amplitude assumption
// (impacts happen on the fixed wedge; only the edges' velocity, and for the
// rotational map their angle, enter the impact rule):
//   - B, linear actuation: flight (6.2), impact rule (6.1), map (6.3), time (6.5);
//   - B~, rotational actuation: impact rule (6.59), map (6.60), J(mu) (6.61).
// Both assume the puck hits the edges alternately, as the thesis does; a flight
// that would return to the same edge first is reported, not silently computed.
//
// Edge motions are intrinsic (see motion.h): for the linear map the edge's
// displacement along its inward normal [m]; for the rotational map its angle mu
// [rad], positive closing the wedge, so that mu_dot > 0 pushes into the wedge.

#include "analytic/motion.h"
#include "analytic/wedge_model.h"

namespace wiper::analytic {

struct EdgeMotions {
  const Motion* right = nullptr;
  const Motion* left = nullptr;
  const Motion& of(Edge edge) const { return edge == Edge::kRight ? *right : *left; }
};

enum class MapStatus {
  kOk,
  kStuck,        // the puck does not leave the edge (post-impact Vn <= 0)
  kSameEdge,     // it would fall back onto the edge it left: outside the map's domain
  kBelowVertex,  // the next impact would be below the vertex (R < 0)
};
const char* to_string(MapStatus status);

// The flight (6.2), (6.5) from one edge to the other in the fixed wedge.
struct WedgeFlight {
  MapStatus status = MapStatus::kOk;
  double Vr_before = 0;  // V_r^-[k+1], along the next edge
  double Vn_before = 0;  // |V_n^-|[k+1], toward the next edge
  double R_next = 0;     // R[k+1]
  double time_s = 0;     // Delta t[k] (6.5)
};
WedgeFlight wedge_flight(const WedgeModel& model, double Vr, double Vn, double R);

struct MapStep {
  MapStatus status = MapStatus::kOk;
  WedgeMapState next;
};

// One application of B (6.3): flight, then the impact rule (6.1) with the next
// edge's normal velocity S_dot = s_dot / sin(theta).
MapStep step_linear_map(const WedgeModel& model, const EdgeMotions& motions,
                        const WedgeMapState& state);

// One application of B~ (6.60): flight in the fixed wedge, then the impact rule
// (6.59) on the edge rotated by mu[k+1], with the edge's local velocity R mu_dot.
MapStep step_rotational_map(const WedgeModel& model, const EdgeMotions& motions,
                            const WedgeMapState& state);

}  // namespace wiper::analytic

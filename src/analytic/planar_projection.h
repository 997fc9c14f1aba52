#pragma once
// The link between the exact planar model (planar_model.h) and the
// small-amplitude maps (wedge_map.h), so that both can start from the same
// state and their next impacts be compared.
//
// The maps' wedge is the planar model's at mu = 0, seen by the puck's centre:
// each arm's line offset inward by r (the centre lines). Its vertex is the
// virtual vertex O where the two nominal centre lines meet; for d = 0 and r = 0
// it is the pivot. For d > 0 or r > 0 the map's R is measured from O, not from a
// pivot, which makes the fixed-arm flight of a disc between offset pivots
// exactly the map's flight (6.2).
//
// Forward (planar -> map), on edge e with nominal direction d_e and inward
// normal n_e (Section 6.2's scaled variables):
//   R = (p - O) . d_e / cos(theta),  Vr = v . d_e / cos(theta),  Vn = v . n_e / sin(theta).
// Inverse (map -> planar): the velocity is the exact inverse, v = Vr cos(theta)
// d_e + Vn sin(theta) n_e; the centre is placed on the ACTUAL centre line of e at
// mu_e(t) (so that the puck touches the arm as it really is at the impact), at
// the point whose projection on d_e from O is R cos(theta). Forward(inverse(x))
// is therefore x exactly; at mu = 0 the centre is O + R cos(theta) d_e.

#include <Eigen/Core>

#include "analytic/planar_model.h"
#include "analytic/wedge_map.h"

namespace wiper::analytic {

// The virtual vertex O: (0, (r - (d/2) cos(theta)) / sin(theta)).
Eigen::Vector2d virtual_vertex(const PlanarGeometry& geometry);

// The map model with the planar model's theta, e and g.
WedgeModel wedge_model_of(const PlanarModel& model);

// The map state of a planar state that sits on (has just left) `edge`.
WedgeMapState to_map_state(const PlanarGeometry& geometry, const PlanarState& state, Edge edge);

// The planar state of a map state, its centre on the actual centre line of
// state.edge at mu_e(t) (see above); last_edge is state.edge.
PlanarState to_planar_state(const PlanarGeometry& geometry, const EdgeMotions& motions,
                            const WedgeMapState& state);

// Their derivatives, for the return map's closed-form Jacobian (planar_saltation.h):
// d(p_x, p_y, v_x, v_y, t) / d(Vr, Vn, R, t) of to_planar_state at `state` (the
// centre slides along the turning arm as t changes), and d(Vr, Vn, R, t) /
// d(p_x, p_y, v_x, v_y, t) of to_map_state on `edge` (linear).
Eigen::Matrix<double, 5, 4> to_planar_state_jacobian(const PlanarGeometry& geometry,
                                                     const EdgeMotions& motions,
                                                     const WedgeMapState& state);
Eigen::Matrix<double, 4, 5> to_map_state_jacobian(const PlanarGeometry& geometry, Edge edge);

}  // namespace wiper::analytic

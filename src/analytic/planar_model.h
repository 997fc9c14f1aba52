#pragma once
// The exact planar hybrid model of Wiper: a disc of radius r in the table plane,
// ballistic flight (5.1) between impacts with two straight arms of length L that
// rotate about their own pivots, Newton's law (5.2) at the contact point. Unlike
// the maps of wedge_map.h nothing here assumes a small actuation amplitude: the
// impact happens where the moving arm really is. This header holds the model
// (constant parameters), the state, and the arms' pose; the event-driven
// dynamics live in planar_dynamics.h, the link to the maps in planar_projection.h.
//
// Table-plane coordinates: x horizontal, y up the table, gravity (0, -g). The
// right arm pivots at (+d/2, 0), the left one at (-d/2, 0). An arm at intrinsic
// rotation mu (positive closes the wedge, as in motion.h and wedge_map.h) makes
// the angle theta - mu with the vertical:
//   right: direction (sin(theta - mu), cos(theta - mu)), inward normal (-cos, sin);
//   left:  direction (-sin(theta - mu), cos(theta - mu)), inward normal (cos, sin).
// The right arm's counter-clockwise rate is therefore +mu_dot, the left arm's
// -mu_dot; in both cases a point at distance s from the pivot moves at s mu_dot
// along the inward normal, so mu_dot > 0 pushes into the wedge.

#include <Eigen/Core>
#include <optional>

#include "analytic/motion.h"
#include "analytic/wedge_map.h"
#include "analytic/wedge_model.h"

namespace wiper::analytic {

struct PlanarGeometry {
  double theta_rad = 0.6981317007977318;  // nominal half-aperture, 40 deg
  double pivot_separation_m = 0.10;       // d: distance between the two pivots
  double edge_length_m = 0.60;            // L: length of each arm from its pivot
  double puck_radius_m = 0.0;             // r: 0 is the thesis's point puck

  // Refuses theta outside (0, 90) deg, d < 0, L <= 0, r < 0.
  void validate() const;
};

struct PlanarModel {
  PlanarGeometry geometry;
  double restitution = 0.7;  // Newton's coefficient e of (5.2)
  double g_mps2 = 2.5390;    // table-plane gravity, 9.81 sin(15 deg)

  // Validates the geometry, e in [0, 1] and g > 0.
  void validate() const;
};

struct PlanarState {
  double t_s = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // the puck's centre [m]
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // [m/s]
  // The edge the puck has just left (post-impact state); empty for a free start.
  std::optional<Edge> last_edge;
};

// Where an arm is and how it moves at one instant.
struct EdgePose {
  Eigen::Vector2d pivot = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::Zero();  // unit, from the pivot to the tip
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();     // unit, into the wedge
  double angular_rate_radps = 0;                        // counter-clockwise positive

  // The arm's velocity at the material point q: omega z x (q - pivot).
  Eigen::Vector2d point_velocity(const Eigen::Vector2d& q) const;
};

Eigen::Vector2d pivot_of(const PlanarGeometry& geometry, Edge edge);
// The pose of `edge` at intrinsic rotation mu (position and velocity of `mu`).
EdgePose edge_pose(const PlanarGeometry& geometry, Edge edge, const MotionSample& mu);
// The pose at time t under the prescribed motions.
EdgePose edge_pose(const PlanarGeometry& geometry, const EdgeMotions& motions, Edge edge,
                   double t_s);
// The pose at mu = 0: the fixed wedge of the maps.
EdgePose nominal_pose(const PlanarGeometry& geometry, Edge edge);

// The ballistic flight (5.1) from `start` to time t: position and velocity only
// (last_edge is kept).
PlanarState ballistic(const PlanarModel& model, const PlanarState& start, double t_s);

// The puck's mechanical energy per unit mass, g y + |v|^2 / 2.
double planar_energy(const PlanarModel& model, const PlanarState& state);

}  // namespace wiper::analytic

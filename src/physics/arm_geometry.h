#pragma once
// The arms' planar geometry in the table-aligned frame, shared by the Bullet
// world and the impact refinement (no Bullet types). Arm 0 is the right arm,
// arm 1 the left; sign_of(arm) turns the intrinsic rate mu_dot into the
// counter-clockwise rate (+1 right, -1 left), as in analytic/planar_model.h.

#include <Eigen/Core>

#include "physics/physics_model.h"

namespace wiper::physics {

struct ArmPose {
  Eigen::Vector2d pivot = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::Zero();  // unit, pivot to tip
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();     // unit, into the wedge
  double ccw_rate_radps = 0;

  Eigen::Vector2d point_velocity(const Eigen::Vector2d& q) const;
};

double sign_of(int arm);
Eigen::Vector2d pivot_of(const PhysicsModel& model, int arm);
// The yaw of the arm's body frame (local x = direction) at intrinsic mu.
double yaw_of(const PhysicsModel& model, int arm, double mu_rad);
// The inverse of yaw_of.
double mu_of_yaw(const PhysicsModel& model, int arm, double yaw_rad);
ArmPose arm_pose(const PhysicsModel& model, int arm, double mu_rad, double mu_dot_radps);
// Signed distance from the puck's surface to the arm's face line (> 0 inside).
double surface_gap(const ArmPose& pose, const Eigen::Vector2d& centre, double radius_m);

}  // namespace wiper::physics

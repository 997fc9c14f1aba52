#include "physics/arm_geometry.h"

#include <cmath>

#include "core/units.h"

namespace wiper::physics {

Eigen::Vector2d ArmPose::point_velocity(const Eigen::Vector2d& q) const {
  const Eigen::Vector2d r = q - pivot;
  return ccw_rate_radps * Eigen::Vector2d(-r.y(), r.x());
}

double sign_of(int arm) { return arm == 0 ? 1.0 : -1.0; }

Eigen::Vector2d pivot_of(const PhysicsModel& model, int arm) {
  return {sign_of(arm) * model.pivot_separation_m / 2, 0.0};
}

double yaw_of(const PhysicsModel& model, int arm, double mu_rad) {
  return kPi / 2 - sign_of(arm) * (model.theta_rad - mu_rad);
}

double mu_of_yaw(const PhysicsModel& model, int arm, double yaw_rad) {
  return model.theta_rad - sign_of(arm) * (kPi / 2 - yaw_rad);
}

ArmPose arm_pose(const PhysicsModel& model, int arm, double mu_rad, double mu_dot_radps) {
  const double a = model.theta_rad - mu_rad;
  const double s = sign_of(arm);
  ArmPose pose;
  pose.pivot = pivot_of(model, arm);
  pose.direction = {s * std::sin(a), std::cos(a)};
  pose.normal = {-s * std::cos(a), std::sin(a)};
  pose.ccw_rate_radps = s * mu_dot_radps;
  return pose;
}

double surface_gap(const ArmPose& pose, const Eigen::Vector2d& centre, double radius_m) {
  return (centre - pose.pivot).dot(pose.normal) - radius_m;
}

}  // namespace wiper::physics

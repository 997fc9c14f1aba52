#include "analytic/planar_model.h"

#include <cmath>
#include <limits>

#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::analytic {

void PlanarGeometry::validate() const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  require_in_range("theta_deg", rad_to_deg(theta_rad), 0.0, 90.0, Bound::kOpen, Bound::kOpen,
                   "deg");
  require_in_range("pivot_separation", pivot_separation_m, 0.0, kInf, Bound::kClosed,
                   Bound::kOpen, "m");
  require_positive("edge_length", edge_length_m, "m");
  require_in_range("puck_radius", puck_radius_m, 0.0, kInf, Bound::kClosed, Bound::kOpen, "m");
}

void PlanarModel::validate() const {
  geometry.validate();
  require_in_range("e", restitution, 0.0, 1.0, Bound::kClosed, Bound::kClosed);
  require_positive("g", g_mps2, "m/s^2");
}

Eigen::Vector2d EdgePose::point_velocity(const Eigen::Vector2d& q) const {
  const Eigen::Vector2d arm = q - pivot;
  return angular_rate_radps * Eigen::Vector2d(-arm.y(), arm.x());
}

Eigen::Vector2d pivot_of(const PlanarGeometry& geometry, Edge edge) {
  const double half = 0.5 * geometry.pivot_separation_m;
  return {edge == Edge::kRight ? half : -half, 0.0};
}

EdgePose edge_pose(const PlanarGeometry& geometry, Edge edge, const MotionSample& mu) {
  const double angle = geometry.theta_rad - mu.position;  // with the vertical
  const double s = std::sin(angle), c = std::cos(angle);
  EdgePose pose;
  pose.pivot = pivot_of(geometry, edge);
  if (edge == Edge::kRight) {
    pose.direction = {s, c};
    pose.normal = {-c, s};
    pose.angular_rate_radps = mu.velocity;  // closing turns the right arm CCW
  } else {
    pose.direction = {-s, c};
    pose.normal = {c, s};
    pose.angular_rate_radps = -mu.velocity;  // and the left arm CW
  }
  return pose;
}

EdgePose edge_pose(const PlanarGeometry& geometry, const EdgeMotions& motions, Edge edge,
                   double t_s) {
  return edge_pose(geometry, edge, motions.of(edge).at(t_s));
}

EdgePose nominal_pose(const PlanarGeometry& geometry, Edge edge) {
  return edge_pose(geometry, edge, MotionSample{});
}

PlanarState ballistic(const PlanarModel& model, const PlanarState& start, double t_s) {
  const double tau = t_s - start.t_s;
  const Eigen::Vector2d gravity(0.0, -model.g_mps2);
  PlanarState state = start;
  state.t_s = t_s;
  state.position = start.position + start.velocity * tau + 0.5 * tau * tau * gravity;  // (5.1)
  state.velocity = start.velocity + tau * gravity;
  return state;
}

double planar_energy(const PlanarModel& model, const PlanarState& state) {
  return model.g_mps2 * state.position.y() + 0.5 * state.velocity.squaredNorm();
}

}  // namespace wiper::analytic

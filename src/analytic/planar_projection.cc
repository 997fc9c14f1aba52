#include "analytic/planar_projection.h"

#include <cmath>

#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::analytic {

Eigen::Vector2d virtual_vertex(const PlanarGeometry& geometry) {
  // By symmetry O is on x = 0; (O - P_right) . n_right = r gives its height.
  const double theta = geometry.theta_rad;
  return {0.0, (geometry.puck_radius_m - 0.5 * geometry.pivot_separation_m * std::cos(theta)) /
                   std::sin(theta)};
}

WedgeModel wedge_model_of(const PlanarModel& model) {
  return {model.geometry.theta_rad, model.restitution, model.g_mps2};
}

WedgeMapState to_map_state(const PlanarGeometry& geometry, const PlanarState& state, Edge edge) {
  const EdgePose nominal = nominal_pose(geometry, edge);
  const double c = std::cos(geometry.theta_rad), s = std::sin(geometry.theta_rad);
  const Eigen::Vector2d from_vertex = state.position - virtual_vertex(geometry);
  // Section 6.2's scaling: Vr = v_r / cos(theta), Vn = v_n / sin(theta), R = r / cos(theta).
  return {state.t_s, edge, state.velocity.dot(nominal.direction) / c,
          state.velocity.dot(nominal.normal) / s, from_vertex.dot(nominal.direction) / c};
}

PlanarState to_planar_state(const PlanarGeometry& geometry, const EdgeMotions& motions,
                            const WedgeMapState& state) {
  const EdgePose nominal = nominal_pose(geometry, state.edge);
  const EdgePose actual = edge_pose(geometry, motions, state.edge, state.t_s);
  const double c = std::cos(geometry.theta_rad), s = std::sin(geometry.theta_rad);
  const double r = geometry.puck_radius_m;
  // The centre q = P + sigma d(mu) + r n(mu) on the actual centre line, with
  // (q - O) . d_nominal = R cos(theta): one linear equation for sigma.
  const double slope = actual.direction.dot(nominal.direction);  // cos(mu)
  if (!(slope > 1e-9)) {
    throw ParameterError("edge rotation mu", format_number(rad_to_deg(std::acos(slope))) + " deg",
                         "(-90, 90) deg", "the arm no longer points up the table");
  }
  const Eigen::Vector2d offset = actual.pivot + r * actual.normal - virtual_vertex(geometry);
  const double sigma = (state.R * c - offset.dot(nominal.direction)) / slope;
  PlanarState planar;
  planar.t_s = state.t_s;
  planar.position = actual.pivot + sigma * actual.direction + r * actual.normal;
  planar.velocity = state.Vr * c * nominal.direction + state.Vn * s * nominal.normal;
  planar.last_edge = state.edge;
  return planar;
}

Eigen::Matrix<double, 5, 4> to_planar_state_jacobian(const PlanarGeometry& geometry,
                                                     const EdgeMotions& motions,
                                                     const WedgeMapState& state) {
  const EdgePose nominal = nominal_pose(geometry, state.edge);
  const EdgePose actual = edge_pose(geometry, motions, state.edge, state.t_s);
  const double c = std::cos(geometry.theta_rad), s = std::sin(geometry.theta_rad);
  const double r = geometry.puck_radius_m;
  const double slope = actual.direction.dot(nominal.direction);
  const Eigen::Vector2d offset = actual.pivot + r * actual.normal - virtual_vertex(geometry);
  const double sigma = (state.R * c - offset.dot(nominal.direction)) / slope;
  // The arm turns rigidly at w: d/dt of its direction a is w J a, J a quarter turn.
  const double w = actual.angular_rate_radps;
  const Eigen::Vector2d direction_dot = w * Eigen::Vector2d(-actual.direction.y(), actual.direction.x());
  const Eigen::Vector2d normal_dot = w * Eigen::Vector2d(-actual.normal.y(), actual.normal.x());
  // sigma slope = R c - offset . d_nominal, differentiated in t.
  const double sigma_dot =
      -(r * normal_dot.dot(nominal.direction) + sigma * direction_dot.dot(nominal.direction)) / slope;
  Eigen::Matrix<double, 5, 4> jacobian = Eigen::Matrix<double, 5, 4>::Zero();
  jacobian.block<2, 1>(0, 2) = (c / slope) * actual.direction;                          // d p / d R
  jacobian.block<2, 1>(0, 3) = sigma_dot * actual.direction + sigma * direction_dot +   // d p / d t
                               r * normal_dot;
  jacobian.block<2, 1>(2, 0) = c * nominal.direction;  // d v / d Vr
  jacobian.block<2, 1>(2, 1) = s * nominal.normal;     // d v / d Vn
  jacobian(4, 3) = 1.0;
  return jacobian;
}

Eigen::Matrix<double, 4, 5> to_map_state_jacobian(const PlanarGeometry& geometry, Edge edge) {
  const EdgePose nominal = nominal_pose(geometry, edge);
  const double c = std::cos(geometry.theta_rad), s = std::sin(geometry.theta_rad);
  Eigen::Matrix<double, 4, 5> jacobian = Eigen::Matrix<double, 4, 5>::Zero();
  jacobian.block<1, 2>(0, 2) = nominal.direction.transpose() / c;  // Vr = v . d / cos(theta)
  jacobian.block<1, 2>(1, 2) = nominal.normal.transpose() / s;     // Vn = v . n / sin(theta)
  jacobian.block<1, 2>(2, 0) = nominal.direction.transpose() / c;  // R = (p - O) . d / cos(theta)
  jacobian(3, 4) = 1.0;
  return jacobian;
}

}  // namespace wiper::analytic

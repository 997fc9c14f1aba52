#include "analytic/planar_saltation.h"

#include <cmath>
#include <stdexcept>

namespace wiper::analytic {

namespace {

// J a: a turned by +90 deg. A rigid rotation at rate w moves every attached
// vector a at w J a (the arm's direction and normal, planar_model.h).
Eigen::Matrix2d quarter_turn() {
  Eigen::Matrix2d turn;
  turn << 0.0, -1.0, 1.0, 0.0;
  return turn;
}

// The gap's gradient at the impact, grad(h) = (n, 0, (p - P) . n_dot), and the
// flight's field after it, f+ = (v+, g, 1).
struct SurfaceAtImpact {
  Eigen::Matrix<double, 1, 5> grad_h = Eigen::Matrix<double, 1, 5>::Zero();
  Eigen::Matrix<double, 5, 1> f_after = Eigen::Matrix<double, 5, 1>::Zero();
};

SurfaceAtImpact surface_at(const PlanarModel& model, const EdgeMotions& motions,
                           const PlanarEvent& impact) {
  const EdgePose pose = edge_pose(model.geometry, motions, impact.edge, impact.state.t_s);
  const Eigen::Vector2d n_dot = pose.angular_rate_radps * (quarter_turn() * pose.normal);
  SurfaceAtImpact surface;
  surface.grad_h.head<2>() = pose.normal.transpose();
  surface.grad_h(4) = (impact.state.position - pose.pivot).dot(n_dot);
  surface.f_after << impact.state.velocity, Eigen::Vector2d(0.0, -model.g_mps2), 1.0;
  return surface;
}

}  // namespace

ExtendedMatrix flight_jacobian(double tau_s) {
  ExtendedMatrix phi = ExtendedMatrix::Identity();
  phi.block<2, 2>(0, 2) = tau_s * Eigen::Matrix2d::Identity();  // p(tau) = p + v tau + g tau^2 / 2
  return phi;
}

ExtendedMatrix impact_saltation(const PlanarModel& model, const EdgeMotions& motions,
                                const PlanarEvent& impact) {
  if (impact.status != PlanarStatus::kImpact)
    throw std::logic_error("impact_saltation: the event is not an impact");
  const double t = impact.state.t_s;
  const Eigen::Vector2d& p = impact.state.position;
  const Eigen::Vector2d& v_before = impact.velocity_before;
  const Eigen::Vector2d& v_after = impact.state.velocity;
  const MotionSample mu = motions.of(impact.edge).at(t);
  const EdgePose pose = edge_pose(model.geometry, impact.edge, mu);
  // The arm's rate and angular acceleration, counter-clockwise positive
  // (closing turns the right arm counter-clockwise, the left one clockwise).
  const double sign = impact.edge == Edge::kRight ? 1.0 : -1.0;
  const double w = pose.angular_rate_radps;
  const double alpha = sign * mu.acceleration;
  const Eigen::Matrix2d J = quarter_turn();
  const Eigen::Vector2d& n = pose.normal;
  const Eigen::Vector2d n_dot = w * (J * n);
  const double r = model.geometry.puck_radius_m;
  const Eigen::Vector2d contact = p - r * n;
  const Eigen::Vector2d u = pose.point_velocity(contact);  // w J (c - P)
  const double e = model.restitution;

  // The reset (5.2): v+ = v - (1 + e) ((v - u) . n) n, u = w J (p - r n - P).
  const double approach = (v_before - u).dot(n);  // grad(h) . f-, negative on an impact
  if (!(std::abs(approach) > 0.0))
    throw std::domain_error("impact_saltation: a graze has no linearisation");
  ExtendedMatrix reset = ExtendedMatrix::Identity();
  // d v+/d v = I - (1 + e) n n^T.
  reset.block<2, 2>(2, 2) = Eigen::Matrix2d::Identity() - (1.0 + e) * n * n.transpose();
  // d v+/d p: through u only, du/dp = w J, so d((v - u) . n)/dp = -w n^T J.
  reset.block<2, 2>(2, 0) = (1.0 + e) * w * n * (n.transpose() * J);
  // d v+/d t at fixed (p, v): the normal turns (n_dot) and the contact point's
  // velocity changes, du/dt = alpha J (c - P) + w J (-r n_dot) = alpha J (c - P) + r w^2 n.
  const Eigen::Vector2d u_dot = alpha * (J * (contact - pose.pivot)) + r * w * w * n;
  const double approach_dot = (v_before - u).dot(n_dot) - u_dot.dot(n);
  reset.block<2, 1>(2, 4) = -(1.0 + e) * (approach_dot * n + approach * n_dot);

  // grad(h) = (n, 0, (p - P) . n_dot); grad(h) . f- = (v- - u(c)) . n (planar_dynamics.h).
  Eigen::Matrix<double, 1, 5> grad_h = Eigen::Matrix<double, 1, 5>::Zero();
  grad_h.head<2>() = n.transpose();
  grad_h(4) = (p - pose.pivot).dot(n_dot);
  const Eigen::Vector2d gravity(0.0, -model.g_mps2);
  Eigen::Matrix<double, 5, 1> f_before, f_after;
  f_before << v_before, gravity, 1.0;
  f_after << v_after, gravity, 1.0;
  return reset + (f_after - reset * f_before) * grad_h / (grad_h * f_before)(0);
}

ExtendedMatrix onto_impact_surface(const PlanarModel& model, const EdgeMotions& motions,
                                   const PlanarEvent& impact) {
  if (impact.status != PlanarStatus::kImpact)
    throw std::logic_error("onto_impact_surface: the event is not an impact");
  const SurfaceAtImpact surface = surface_at(model, motions, impact);
  // grad(h) . f+ is the relative normal velocity after the impact, -e times
  // the one before: zero only for e = 0, when the puck stays on the arm.
  const double leaving = (surface.grad_h * surface.f_after)(0);
  if (!(std::abs(leaving) > 0.0))
    throw std::domain_error("onto_impact_surface: the puck does not leave the arm");
  return ExtendedMatrix::Identity() - surface.f_after * surface.grad_h / leaving;
}

}  // namespace wiper::analytic

#include "physics/impact_refinement.h"

#include <algorithm>
#include <cmath>

namespace wiper::physics {

Eigen::Vector2d Flight::position_at(double t_s) const {
  const double tau = t_s - t0_s;
  return position + velocity * tau + acceleration * (tau * tau / 2);
}

Eigen::Vector2d Flight::velocity_at(double t_s) const {
  return velocity + acceleration * (t_s - t0_s);
}

double refine_instant(const std::function<double(double)>& gap, double t_lo, double t_hi) {
  double g_lo = gap(t_lo), g_hi = gap(t_hi);
  if (!(g_lo > 0)) return t_lo;
  if (g_hi > 0) return t_hi;
  for (int i = 0; i < 100 && t_hi - t_lo > 1e-14; ++i) {
    // Secant (regula falsi) kept inside the middle 80% so that bisection's
    // convergence bounds the worst case.
    double t = t_lo + (t_hi - t_lo) * g_lo / (g_lo - g_hi);
    const double margin = 0.1 * (t_hi - t_lo);
    t = std::clamp(t, t_lo + margin, t_hi - margin);
    if (i % 2 == 1) t = 0.5 * (t_lo + t_hi);
    const double g = gap(t);
    if (g > 0) {
      t_lo = t;
      g_lo = g;
    } else {
      t_hi = t;
      g_hi = g;
    }
    if (g == 0) break;
  }
  return t_hi;
}

Eigen::Vector2d newton_impact(const ArmPose& pose, const Eigen::Vector2d& contact,
                              const Eigen::Vector2d& velocity, double restitution) {
  const double relative = (velocity - pose.point_velocity(contact)).dot(pose.normal);
  return velocity - (1 + restitution) * relative * pose.normal;
}

}  // namespace wiper::physics

#pragma once
// The exact pieces of an impact that Bullet's fixed step blurs (no Bullet
// types): the puck's ballistic flight, the instant its surface meets an arm's
// face inside a step, and Newton's law (5.2) for an infinite-mass arm.

#include <Eigen/Core>
#include <functional>

#include "physics/arm_geometry.h"

namespace wiper::physics {

struct Flight {
  double t0_s = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();

  Eigen::Vector2d position_at(double t_s) const;
  Eigen::Vector2d velocity_at(double t_s) const;
};

// The root of gap(t) in [t_lo, t_hi] with gap(t_lo) > 0 >= gap(t_hi), to about
// 1e-13 s (bisection safeguarded secant). Returns t_lo or t_hi if the signs do
// not bracket a root (the caller's fallback).
double refine_instant(const std::function<double(double)>& gap, double t_lo, double t_hi);

// Newton's law (5.2) at the contact point of `pose`: the relative normal
// velocity is reversed and scaled by e, the tangential velocity kept.
Eigen::Vector2d newton_impact(const ArmPose& pose, const Eigen::Vector2d& contact,
                              const Eigen::Vector2d& velocity, double restitution);

}  // namespace wiper::physics

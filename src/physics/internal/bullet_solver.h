#pragma once
// The Bullet settings that make Newton's restitution come out right at every
// impact speed (docs/physics.md, engine-notes), and the conversions between
// Bullet's vectors and the table plane's. INTERNAL to
// src/physics: it includes Bullet.

#include <Eigen/Core>
#include <btBulletDynamicsCommon.h>

namespace wiper::physics {

// Gauss-Seidel iterations: Bullet's default 10 leave a contact and a servo
// acting on the same body unconverged (e came out 0.687 for 0.7 at 0.2 m/s).
inline constexpr int kSolverIterations = 60;

// Restitution at every speed (no 0.2 m/s threshold), split impulse for all
// penetrations (no Baumgarte energy gain), kSolverIterations.
void configure_impact_solver(btContactSolverInfo& info);

inline btVector3 to_bt(const Eigen::Vector2d& v, double z = 0) { return {v.x(), v.y(), z}; }
inline btVector3 to_bt3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline Eigen::Vector2d to_2d(const btVector3& v) { return {v.x(), v.y()}; }

}  // namespace wiper::physics

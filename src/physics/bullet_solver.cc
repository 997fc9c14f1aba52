#include "physics/internal/bullet_solver.h"

namespace wiper::physics {

void configure_impact_solver(btContactSolverInfo& info) {
  // Default 0.2 m/s: slower impacts would get e = 0; we want e at every speed.
  info.m_restitutionVelocityThreshold = 0;
  // Split impulse keeps penetration recovery out of the velocities (no energy gain)...
  info.m_splitImpulse = 1;
  // ...and its default threshold (-0.04) lets shallow penetrations use Baumgarte, inflating e.
  info.m_splitImpulsePenetrationThreshold = 0;
  info.m_numIterations = kSolverIterations;
}

}  // namespace wiper::physics

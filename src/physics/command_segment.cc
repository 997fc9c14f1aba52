#include "physics/internal/command_segment.h"

#include <cstddef>

namespace wiper::physics {

double CommandSegment::position(int arm, double t_s) const {
  const ArmSetpoint& s = command.arms[static_cast<std::size_t>(arm)];
  const double tau = t_s - t0_s;
  return s.position + s.velocity * tau + s.acceleration * tau * tau / 2;
}

double CommandSegment::velocity(int arm, double t_s) const {
  const ArmSetpoint& s = command.arms[static_cast<std::size_t>(arm)];
  return s.velocity + s.acceleration * (t_s - t0_s);
}

double CommandSegment::acceleration(int arm) const { return command.arms[static_cast<std::size_t>(arm)].acceleration; }

}  // namespace wiper::physics

#include "controllers/controller.h"

#include <algorithm>
#include <cmath>

namespace wiper::controllers {

ArmCommand clamp_to_range(const ArmCommand& command, const PlantConstants& constants) {
  ArmCommand clamped = command;
  for (int i = 0; i < constants.arm_count; ++i) {
    ArmSetpoint& s = clamped.arms[i];
    const double lo = constants.arm_min[i], hi = constants.arm_max[i];
    if (!std::isfinite(s.position) || !std::isfinite(s.velocity) || !std::isfinite(s.acceleration)) {
      s = {0.5 * (lo + hi), 0.0, 0.0};
      continue;
    }
    if (s.position <= lo) {
      s.position = lo;
      s.velocity = std::max(s.velocity, 0.0);
      s.acceleration = std::max(s.acceleration, 0.0);
    } else if (s.position >= hi) {
      s.position = hi;
      s.velocity = std::min(s.velocity, 0.0);
      s.acceleration = std::min(s.acceleration, 0.0);
    }
  }
  return clamped;
}

}  // namespace wiper::controllers

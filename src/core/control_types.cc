#include "core/control_types.h"

#include <cmath>

namespace wiper {

const char* to_string(PlantKind kind) {
  switch (kind) {
    case PlantKind::kBall: return "ball";
    case PlantKind::kSquareWedge: return "square-wedge";
    case PlantKind::kWiper: return "wiper";
  }
  return "?";
}

bool is_finite(const ArmCommand& command, int arm_count) {
  for (int i = 0; i < arm_count; ++i) {
    const ArmSetpoint& s = command.arms[i];
    if (!std::isfinite(s.position) || !std::isfinite(s.velocity) || !std::isfinite(s.acceleration))
      return false;
  }
  return true;
}

}  // namespace wiper

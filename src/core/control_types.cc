#include "core/control_types.h"

#include <cmath>

#include "core/enum_names.h"

namespace wiper {

const char* to_string(PlantKind kind) {
  return enum_name<PlantKind::kWiper>(kind, {"ball", "square-wedge", "wiper"});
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

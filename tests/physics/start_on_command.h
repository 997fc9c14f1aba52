#pragma once
// Starts the arms of a physics plant where a controller's first command puts
// them, at its rate (else the servo saturates for about a second catching up:
// docs/physics.md).

#include "controllers/controller.h"
#include "physics/physics_plant.h"

namespace wiper::physics::test {

inline void start_arms_on_first_command(PhysicsPlantConfig& config,
                                        controllers::Controller& controller) {
  const PlantConstants constants = PhysicsPlant(config).nominal_constants();
  controller.reset(constants, config.t0_s);
  ArmMeasurement at_start;
  at_start.t_s = config.t0_s;
  const ArmCommand first = controller.on_tick(at_start);
  for (int i = 0; i < 2; ++i) config.arms[i] = {first.arms[i].position, first.arms[i].velocity};
}

}  // namespace wiper::physics::test

#include "physics/physics_plant.h"

namespace wiper::physics {

PhysicsPlant::PhysicsPlant(const PhysicsPlantConfig& config)
    : RefiningPlant(RefiningWorld(config.model, config.t0_s, config.puck, config.arms), SpinSense::kSame, false),
      config_(config) {}

PlantConstants PhysicsPlant::nominal_constants() const {
  const PhysicsModel& m = config_.model;
  PlantConstants constants;
  constants.kind = PlantKind::kWiper;
  constants.arm_count = 2;
  constants.g_mps2 = m.plane_gravity_mps2();
  constants.restitution = m.contact.restitution;
  constants.theta_rad = m.theta_rad;
  constants.pivot_separation_m = m.pivot_separation_m;
  constants.arm_length_m = m.arm.length_m;
  constants.arm_min = {config_.arm_min_rad, config_.arm_min_rad};
  constants.arm_max = {config_.arm_max_rad, config_.arm_max_rad};
  constants.tick_s = m.step_s;
  return constants;
}

}  // namespace wiper::physics

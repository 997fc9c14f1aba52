#include "physics/physics_plant.h"

namespace wiper::physics {

PhysicsPlant::PhysicsPlant(const PhysicsPlantConfig& config)
    : RefiningPlant(RefiningWorld(config.model, config.t0_s, config.puck, config.arms), SpinSense::kSame, false),
      config_(config) {}

PlantConstants PhysicsPlant::nominal_constants() const {
  const PhysicsModel& m = config_.model;
  return constants(PlantKind::kWiper, m.plane_gravity_mps2(), m.contact.restitution, m.theta_rad,
                   m.pivot_separation_m, m.arm.length_m, config_.arm_min_rad, config_.arm_max_rad);
}

}  // namespace wiper::physics

#include "physics/physics_plant.h"

#include <cmath>

#include "core/parameter_error.h"

namespace wiper::physics {

PhysicsPlant::PhysicsPlant(const PhysicsPlantConfig& config)
    : config_(config), world_(config.model, config.t0_s, config.puck, config.arms) {}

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

ArmMeasurement PhysicsPlant::measure_arms() const {
  ArmMeasurement measurement;
  measurement.t_s = world_.time_s();
  measurement.arm_count = 2;
  for (int i = 0; i < 2; ++i) measurement.arms[static_cast<std::size_t>(i)] = world_.arm(i);
  return measurement;
}

PlantSnapshot PhysicsPlant::snapshot() const {
  const ObjectState puck = world_.puck();
  PlantSnapshot snapshot;
  snapshot.t_s = world_.time_s();
  snapshot.x_m = puck.position.x();
  snapshot.y_m = puck.position.y();
  snapshot.vx_mps = puck.velocity.x();
  snapshot.vy_mps = puck.velocity.y();
  snapshot.spin_rad = spin_rad_;
  snapshot.arm_count = 2;
  for (int i = 0; i < 2; ++i) snapshot.arm_position[static_cast<std::size_t>(i)] = world_.arm(i).position;
  return snapshot;
}

PlantStatus PhysicsPlant::advance(double t_end_s, const ArmCommand& command,
                                  std::vector<TrueImpact>& impacts) {
  const double t0 = world_.time_s(), dt = config_.model.step_s;
  const double steps = (t_end_s - t0) / dt;
  const double whole = std::round(steps);
  if (!(whole >= 0) || std::abs(steps - whole) > 1e-9 * std::max(1.0, whole))
    throw ParameterError("advance.t_end", format_number(t_end_s) + " s",
                         "time_s() plus a whole number of steps of " + format_number(dt) + " s");
  std::vector<ImpactRecord> fresh;
  for (long k = 0; k < static_cast<long>(whole) && world_.lost_reason().empty(); ++k) {
    const double yaw_before = world_.puck_yaw_rad();
    world_.step(command, t0, fresh);
    // One step turns the puck by far less than pi, so the wrapped difference is the turn.
    spin_rad_ += std::remainder(world_.puck_yaw_rad() - yaw_before, 2.0 * M_PI);
  }
  for (const ImpactRecord& impact : fresh) {
    impacts.push_back(impact.truth);
    records_.push_back(impact);
  }
  return world_.lost_reason().empty() ? PlantStatus::kRunning : PlantStatus::kLost;
}

}  // namespace wiper::physics

#pragma once
// PhysicsPlant: the Bullet world of the Wiper machine (physics_world.h) behind
// the Plant interface (plant/plant.h), a drop-in replacement for the analytic
// plants (analytic/plants.h): the same intrinsic arm coordinates, the same
// TrueImpact records, kLost with a reason when the puck leaves the wedge.
//
//   inputs   ArmCommand per tick, held as a quadratic from the tick's start
//   outputs  ArmMeasurement (the arms' bodies), TrueImpact per impact
//   ground truth for tests and recorders: impact_records(), puck()

#include <string>
#include <vector>

#include "plant/plant.h"
#include "physics/physics_world.h"

namespace wiper::physics {

struct PhysicsPlantConfig {
  PhysicsModel model;
  double t0_s = 0;
  ObjectState puck;                           // the puck's free start
  std::array<ArmSample, 2> arms{};          // the arms' start (position, rate)
  double arm_min_rad = -0.6, arm_max_rad = 0.6;  // the range reported to controllers
};

class PhysicsPlant final : public Plant {
 public:
  explicit PhysicsPlant(const PhysicsPlantConfig& config);  // validates (ParameterError)
  PlantConstants nominal_constants() const override;
  double time_s() const override { return world_.time_s(); }
  ArmMeasurement measure_arms() const override;
  // t_end_s - time_s() must be a whole number of physics steps (to 1e-9 of a step).
  PlantStatus advance(double t_end_s, const ArmCommand& command,
                      std::vector<TrueImpact>& impacts) override;
  std::string lost_reason() const override { return world_.lost_reason(); }
  PlantSnapshot snapshot() const override;

  ObjectState puck() const { return world_.puck(); }
  // PhysicsWorld::arm_drive_acceleration: what motor and weight alone did to arm i in the last step.
  double arm_drive_acceleration(int i) const { return world_.arm_drive_acceleration(i); }
  const std::vector<ImpactRecord>& impact_records() const override { return records_; }

 private:
  PhysicsPlantConfig config_;
  PhysicsWorld world_;
  std::vector<ImpactRecord> records_;
  double spin_rad_ = 0;  // the puck's yaw, unwrapped step by step
};

}  // namespace wiper::physics

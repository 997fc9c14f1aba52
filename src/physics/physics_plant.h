#pragma once
// PhysicsPlant: the Bullet world of the Wiper machine (refining_world.h) behind
// the Plant interface (plant/plant.h), a drop-in replacement for the analytic
// plants (analytic/plants.h): the same intrinsic arm coordinates, the same
// TrueImpact records, kLost with a reason when the puck leaves the wedge.
//
//   inputs   ArmCommand per tick, held as a quadratic from the tick's start
//   outputs  ArmMeasurement (the arms' bodies), TrueImpact per impact
//   ground truth for tests and recorders: impact_records(), puck()

#include "physics/refining_plant.h"

namespace wiper::physics {

struct PhysicsPlantConfig {
  PhysicsModel model;
  double t0_s = 0;
  ObjectState puck;                           // the puck's free start
  std::array<ArmSample, 2> arms{};          // the arms' start (position, rate)
  double arm_min_rad = -0.6, arm_max_rad = 0.6;  // the range reported to controllers
};

class PhysicsPlant final : public RefiningPlant {
 public:
  explicit PhysicsPlant(const PhysicsPlantConfig& config);  // validates (ParameterError)
  PlantConstants nominal_constants() const override;

  ObjectState puck() const { return world_.object(); }
  // RefiningWorld::edge_drive_acceleration: what motor and weight alone did to arm i in the last step.
  double arm_drive_acceleration(int i) const { return world_.edge_drive_acceleration(i); }

 private:
  PhysicsPlantConfig config_;
};

}  // namespace wiper::physics

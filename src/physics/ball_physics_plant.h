#pragma once
// BallPhysicsPlant: the 1D ball on a vibrating paddle (variant_plants.h) in a
// Bullet plate world: a sphere held to the vertical axis above a paddle that
// slides along it. The analytic BallPlant (analytic/plants.h) is its ideal
// mode's reference.
//
//   inputs   ArmCommand per tick: arm 0 the paddle's height [m]
//   outputs  ArmMeasurement (one arm), TrueImpact (contact_position and
//            arm_position: the paddle's height at the impact, as BallPlant's)
//   ground truth: impact_records(), ball() (x = 0, y the centre's height)

#include <string>

#include "physics/refining_plant.h"
#include "physics/variant_plants.h"

namespace wiper::physics {

// The plate world the plant runs (y up, the ball on x = 0).
PlateWorldModel ball_world_model(const BallPhysicsConfig& config);

class BallPhysicsPlant final : public RefiningPlant {
 public:
  explicit BallPhysicsPlant(const BallPhysicsConfig& config);  // validates (ParameterError)
  PlantConstants nominal_constants() const override;

  ObjectState ball() const { return world_.object(); }

 private:
  BallPhysicsConfig config_;
  void to_plant(ImpactRecord& impact) const override;
  using RefiningPlant::to_plant;
  std::string lost(const RefiningWorld& world) const override;
};

}  // namespace wiper::physics

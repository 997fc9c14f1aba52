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
#include <vector>

#include "physics_variants/plate_world.h"
#include "physics_variants/variant_plants.h"

namespace wiper::physics_variants {

// The plate world the plant runs (y up, the ball on x = 0).
PlateWorldModel ball_world_model(const BallPhysicsConfig& config);

class BallPhysicsPlant final : public Plant {
 public:
  explicit BallPhysicsPlant(const BallPhysicsConfig& config);  // validates (ParameterError)
  PlantConstants nominal_constants() const override;
  double time_s() const override { return world_.time_s(); }
  ArmMeasurement measure_arms() const override;
  // t_end_s - time_s() must be a whole number of steps (to 1e-9 of a step).
  PlantStatus advance(double t_end_s, const ArmCommand& command, std::vector<TrueImpact>& impacts) override;
  std::string lost_reason() const override { return lost_reason_; }
  PlantSnapshot snapshot() const override;

  ObjectState ball() const { return world_.object(); }
  const std::vector<ImpactRecord>& impact_records() const override { return records_; }

 private:
  BallPhysicsConfig config_;
  PlateWorld world_;
  std::vector<ImpactRecord> records_;
  std::string lost_reason_;
  void check_lost();
};

}  // namespace wiper::physics_variants

#pragma once
// RefiningPlant: a RefiningWorld (refining_world.h) behind the Plant
// interface (plant/plant.h), what every Bullet plant shares: whole steps per
// tick, the object's spin unwrapped step by step, the snapshot, the lost
// reason and the truth records. The plants (physics_plant.h,
// square_wedge_physics_plant.h, ball_physics_plant.h) add their constants,
// their frame and their lost checks.

#include <string>
#include <vector>

#include "plant/plant.h"
#include "physics/refining_world.h"

namespace wiper::physics {

// How the world's rotation about z reads as the plant's spin.
enum class SpinSense {
  kSame,      // the world is the plant's frame
  kMirrored,  // the world is the plant's mirror image (the square wedge); yaws wrapped
  kNone,      // a point (the ball): no spin
};

class RefiningPlant : public Plant {
 public:
  double time_s() const override { return world_.time_s(); }
  ArmMeasurement measure_arms() const override;
  // t_end_s - time_s() must be a whole number of steps (to 1e-9 of a step).
  PlantStatus advance(double t_end_s, const ArmCommand& command, std::vector<TrueImpact>& impacts) override;
  std::string lost_reason() const override { return world_.lost_reason(); }
  PlantSnapshot snapshot() const override;
  const std::vector<ImpactRecord>& impact_records() const override { return records_; }

 protected:
  // `checks_lost`: the plant's own lost() replaces the world's lost check.
  RefiningPlant(RefiningWorld world, SpinSense spin, bool checks_lost);
  RefiningPlant(const RefiningPlant&) = delete;
  RefiningPlant& operator=(const RefiningPlant&) = delete;
  // The plant's constants: the edge count and the tick are the world's.
  PlantConstants constants(PlantKind kind, double g_mps2, double restitution, double theta_rad,
                           double pivot_separation_m, double arm_length_m, double arm_min, double arm_max) const;
  // The object's state in the plant's frame.
  virtual ObjectState to_plant(const ObjectState& world_state) const { return world_state; }
  // An impact found in the world, before it is reported: into the plant's frame.
  virtual void to_plant(ImpactRecord& impact) const;
  // How the object was lost, or empty (RefiningWorld::LostCheck), if checks_lost.
  virtual std::string lost(const RefiningWorld&) const { return ""; }

  RefiningWorld world_;

 private:
  SpinSense spin_;
  std::vector<ImpactRecord> records_;
  double spin_rad_ = 0;  // the object's yaw in the plant's frame, unwrapped step by step
  double yaw() const;
};

}  // namespace wiper::physics

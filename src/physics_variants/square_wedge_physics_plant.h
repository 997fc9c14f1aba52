#pragma once
// SquareWedgePhysicsPlant: the square wedge with sliding edges (variant_plants.h)
// in a Bullet plate world whose axes are the edges' normals: world x = p . n_r,
// world y = p . n_l (orthogonal at 45 deg), so each edge slides along a world
// axis and the puck's motion along each is the 1D ball of Section 5.2.
//
//   inputs   ArmCommand per tick: arm 0 the right edge, arm 1 the left [m]
//   outputs  ArmMeasurement, TrueImpact (contact_position: where along the
//            edge's face, from its point at the vertex when both edges are at 0)
//   ground truth: impact_records() and puck() in the table frame

#include <string>
#include <vector>

#include "physics_variants/plate_world.h"
#include "physics_variants/variant_plants.h"

namespace wiper::physics_variants {

// The plate world the plant runs (world x = p . n_r, y = p . n_l) and the
// puck's start in it; the benchmark steps a bare world of the same model.
PlateWorldModel square_wedge_world_model(const SquareWedgePhysicsConfig& config);
ObjectState square_wedge_world_start(const SquareWedgePhysicsConfig& config);

class SquareWedgePhysicsPlant final : public Plant {
 public:
  explicit SquareWedgePhysicsPlant(const SquareWedgePhysicsConfig& config);  // validates (ParameterError)
  PlantConstants nominal_constants() const override;
  double time_s() const override { return world_.time_s(); }
  ArmMeasurement measure_arms() const override;
  // t_end_s - time_s() must be a whole number of steps (to 1e-9 of a step).
  PlantStatus advance(double t_end_s, const ArmCommand& command, std::vector<TrueImpact>& impacts) override;
  std::string lost_reason() const override { return lost_reason_; }
  PlantSnapshot snapshot() const override;

  ObjectState puck() const;  // table frame
  const std::vector<ImpactRecord>& impact_records() const override { return records_; }  // table frame

 private:
  SquareWedgePhysicsConfig config_;
  PlateWorld world_;
  std::vector<ImpactRecord> records_;
  double spin_rad_ = 0;  // in the table frame, unwrapped step by step
  std::string lost_reason_;
  void check_lost();
};

}  // namespace wiper::physics_variants

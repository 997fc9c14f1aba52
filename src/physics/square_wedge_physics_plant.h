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

#include "physics/refining_plant.h"
#include "physics/variant_plants.h"

namespace wiper::physics {

// The plate world the plant runs (world x = p . n_r, y = p . n_l) and the
// puck's start in it; the benchmark steps a bare world of the same model.
PlateWorldModel square_wedge_world_model(const SquareWedgePhysicsConfig& config);
ObjectState square_wedge_world_start(const SquareWedgePhysicsConfig& config);

class SquareWedgePhysicsPlant final : public RefiningPlant {
 public:
  explicit SquareWedgePhysicsPlant(const SquareWedgePhysicsConfig& config);  // validates (ParameterError)
  PlantConstants nominal_constants() const override;

  ObjectState puck() const { return to_plant(world_.object()); }  // table frame
  // impact_records() and snapshot() are in the table frame too.

 private:
  SquareWedgePhysicsConfig config_;
  ObjectState to_plant(const ObjectState& world_state) const override;
  using RefiningPlant::to_plant;
  std::string lost(const RefiningWorld& world) const override;
};

}  // namespace wiper::physics

// Friction turns the square wedge's puck the way Coulomb says, in the table
// frame (docs/recording.md: counter-clockwise about the table normal): the
// plate world is the table's mirror image, and the plant turns it back.
#include <gtest/gtest.h>

#include "physics/square_wedge_physics_plant.h"
#include "variant_harness.h"

namespace wiper::physics {
namespace {

using testing::from_heights;

// The puck thrown at one edge with `along` m/s along it, away from the vertex,
// the other edge far: the spin its first impact leaves, and the angle turned
// ten steps later.
struct FirstImpact {
  double spin_after_radps, spin_rad;
};
FirstImpact first_impact(int edge, double along) {
  SquareWedgePhysicsConfig config;
  config.contact.friction = 0.3;
  config.puck_position_m = edge == 0 ? from_heights(0.04, 0.3) : from_heights(0.3, 0.04);
  config.puck_velocity_mps = edge == 0 ? from_heights(-2.0, along) : from_heights(along, -2.0);
  SquareWedgePhysicsPlant plant(config);
  std::vector<TrueImpact> impacts;
  while (impacts.empty() && plant.time_s() < 0.1) plant.advance(plant.time_s() + 1e-3, {}, impacts);
  EXPECT_EQ(impacts.size(), 1u);
  EXPECT_EQ(impacts.at(0).arm, edge);
  // A few more steps, for the turn to show in the accumulated angle.
  for (int k = 0; k < 10; ++k) plant.advance(plant.time_s() + 1e-3, {}, impacts);
  return {plant.impact_records().at(0).after.spin_radps, plant.snapshot().spin_rad};
}

// Sliding up the right edge (n_r = (-c, c)), the contact point, on the puck's
// lower right, is dragged back down the edge: a clockwise turn.
TEST(VariantFriction, SlidingUpTheRightEdgeTurnsThePuckClockwise) {
  const FirstImpact hit = first_impact(0, 0.5);
  EXPECT_LT(hit.spin_after_radps, -1.0);
  EXPECT_LT(hit.spin_rad, 0.0);
}

// Its mirror image on the left edge turns counter-clockwise.
TEST(VariantFriction, SlidingUpTheLeftEdgeTurnsThePuckCounterClockwise) {
  const FirstImpact hit = first_impact(1, 0.5);
  EXPECT_GT(hit.spin_after_radps, 1.0);
  EXPECT_GT(hit.spin_rad, 0.0);
}

}  // namespace
}  // namespace wiper::physics

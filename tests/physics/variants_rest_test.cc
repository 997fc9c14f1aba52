// An inelastic object dropped on still plates bounces ever lower and comes to
// rest: finitely many impacts, then a resting contact that neither sinks nor
// drifts (the ball on its paddle, the puck in the wedge's vertex), and whose
// reported velocity is zero, not the half-step offset -g dt / 2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "physics/ball_physics_plant.h"
#include "physics/square_wedge_physics_plant.h"
#include "variant_harness.h"

namespace wiper::physics {
namespace {

using physics::PhysicsMode;

class VariantRest : public ::testing::TestWithParam<PhysicsMode> {};

TEST_P(VariantRest, BallComesToRestOnThePaddle) {
  BallPhysicsConfig config;
  config.mode = GetParam();
  BallPhysicsPlant plant(config);
  const testing::Drive run = testing::drive(plant, [](double) { return ArmCommand{}; }, 100000, 4000);
  ASSERT_EQ(run.status, PlantStatus::kRunning) << plant.lost_reason();
  const double height = plant.ball().position.y() - config.ball.radius_m - plant.measure_arms().arms[0].position;
  std::printf("ball, %s: %zu impacts, then at rest %.2e m above the paddle, %.2e m/s\n",
              GetParam() == PhysicsMode::kFull ? "full" : "ideal", run.impacts.size(), height,
              plant.ball().velocity.y());
  // A drop of 0.28 m at e = 0.7 bounces for 2 sqrt(2 h / g) / (1 - e) = 1.6 s.
  EXPECT_LT(run.impacts.size(), 60u);
  EXPECT_LT(run.impacts.back().t_s, 2.0);
  EXPECT_NEAR(height, 0.0, 1e-4);
  EXPECT_NEAR(plant.ball().velocity.y(), 0.0, 1e-6);  // not -g dt / 2: the half-step offset is off at rest
}

TEST_P(VariantRest, PuckComesToRestInTheVertex) {
  SquareWedgePhysicsConfig config;
  config.mode = GetParam();
  config.puck_position_m = {0.05, 0.3};
  SquareWedgePhysicsPlant plant(config);
  const testing::Drive run = testing::drive(plant, [](double) { return ArmCommand{}; }, 100000, 6000);
  ASSERT_EQ(run.status, PlantStatus::kRunning) << plant.lost_reason();
  const ObjectState puck = plant.puck();
  // At rest in the vertex the centre is r from both faces: (0, sqrt 2 r).
  const double r = config.puck.radius_m;
  std::printf("puck, %s: %zu impacts, then at (%.2e, %.6f) m, |v| %.2e m/s\n",
              GetParam() == PhysicsMode::kFull ? "full" : "ideal", run.impacts.size(), puck.position.x(),
              puck.position.y(), puck.velocity.norm());
  EXPECT_LT(run.impacts.size(), 200u);
  EXPECT_NEAR(puck.position.x(), 0.0, 1e-4);
  EXPECT_NEAR(puck.position.y(), std::sqrt(2.0) * r, 1e-4);
  EXPECT_LT(puck.velocity.norm(), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(BothModes, VariantRest, ::testing::Values(PhysicsMode::kFull, PhysicsMode::kIdeal));

}  // namespace
}  // namespace wiper::physics

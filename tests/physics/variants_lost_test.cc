// A lost object ends the run with a reason, in bounded time, never a hang:
// over an edge's tip, past an edge's lower end, through a plate, flown away.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "physics/ball_physics_plant.h"
#include "physics/square_wedge_physics_plant.h"
#include "variant_harness.h"

namespace wiper::physics {
namespace {

using physics::PhysicsMode;
using testing::from_heights;

ArmCommand hold(double right, double left = 0.0) {
  ArmCommand c;
  c.arms[0] = {right, 0.0, 0.0};
  c.arms[1] = {left, 0.0, 0.0};
  return c;
}

// Runs at most 5 s; returns the reason (empty if still running).
std::string run_until_lost(Plant& plant, const std::function<ArmCommand(double)>& command) {
  const testing::Drive run = testing::drive(plant, command, 1000000, 5000);
  if (run.status != PlantStatus::kLost) return {};
  // Once lost, the plant stays lost and returns at once.
  std::vector<TrueImpact> none;
  EXPECT_EQ(plant.advance(plant.time_s() + 1e-3, command(plant.time_s()), none), PlantStatus::kLost);
  EXPECT_TRUE(none.empty());
  std::printf("lost: %s\n", plant.lost_reason().c_str());
  return plant.lost_reason();
}

class VariantWedgeLost : public ::testing::TestWithParam<PhysicsMode> {};

TEST_P(VariantWedgeLost, OverTheTipOfAnEdge) {
  SquareWedgePhysicsConfig config;
  config.mode = GetParam();
  // Thrown hard up the left edge's face: it passes the right edge's tip (0.6 m).
  config.puck_position_m = from_heights(0.05, 0.2);
  config.puck_velocity_mps = from_heights(0.3, 2.5);
  SquareWedgePhysicsPlant plant(config);
  const std::string reason = run_until_lost(plant, [](double) { return hold(0.0); });
  EXPECT_NE(reason.find("flew over the tip of the right edge"), std::string::npos) << reason;
}

TEST_P(VariantWedgeLost, PastTheLowerEndOfAnEdge) {
  SquareWedgePhysicsConfig config;
  config.mode = GetParam();
  config.edge_min_m = -0.5;
  config.puck_position_m = from_heights(0.2, 0.2);
  SquareWedgePhysicsPlant plant(config);
  // The left edge retracts 0.3 m, beyond the right face's 0.1 m overlap: the
  // vertex opens and the puck slides out along the left face... past the
  // right edge's lower end.
  const std::string reason = run_until_lost(plant, [](double t) {
    ArmCommand c = hold(0.0, -0.3);
    if (t < 0.3) c.arms[1] = {-t, -1.0, 0.0};
    return c;
  });
  EXPECT_NE(reason.find("past the lower end of the right edge"), std::string::npos) << reason;
}

TEST_P(VariantWedgeLost, ThroughAThinEdge) {
  SquareWedgePhysicsConfig config;
  config.mode = GetParam();
  config.edge.width_m = 0.001;
  config.motor.speed_limit_mps = 200;
  config.puck_position_m = from_heights(0.04, 0.3);
  config.puck_velocity_mps = from_heights(-80.0, 0.0);  // 8 cm per step, more than r + width
  SquareWedgePhysicsPlant plant(config);
  const std::string reason = run_until_lost(plant, [](double) { return hold(0.0); });
  EXPECT_NE(reason.find("tunnelled through the right edge"), std::string::npos) << reason;
}

TEST_P(VariantWedgeLost, FlownAway) {
  SquareWedgePhysicsConfig config;
  config.mode = GetParam();
  config.escape_distance_m = 1.0;
  config.edge.length_m = 3.0;
  config.puck_position_m = from_heights(0.2, 0.2);
  config.puck_velocity_mps = {0.0, 4.0};  // straight up the table: apex 3.2 m
  SquareWedgePhysicsPlant plant(config);
  const std::string reason = run_until_lost(plant, [](double) { return hold(0.0); });
  EXPECT_NE(reason.find("flew away"), std::string::npos) << reason;
}

INSTANTIATE_TEST_SUITE_P(BothModes, VariantWedgeLost, ::testing::Values(PhysicsMode::kFull, PhysicsMode::kIdeal));

class VariantBallLost : public ::testing::TestWithParam<PhysicsMode> {};

TEST_P(VariantBallLost, FlownAway) {
  BallPhysicsConfig config;
  config.mode = GetParam();
  config.escape_height_m = 1.0;
  config.ball_velocity_mps = 6.0;  // apex 1.8 m
  BallPhysicsPlant plant(config);
  const std::string reason = run_until_lost(plant, [](double) { return hold(0.0); });
  EXPECT_NE(reason.find("flew away"), std::string::npos) << reason;
}

TEST_P(VariantBallLost, ThroughAThinPaddle) {
  BallPhysicsConfig config;
  config.mode = GetParam();
  config.paddle.width_m = 0.001;
  config.ball_height_m = 0.05;
  config.ball_velocity_mps = -60.0;  // 6 cm per step, more than r + width
  BallPhysicsPlant plant(config);
  const std::string reason = run_until_lost(plant, [](double) { return hold(0.0); });
  EXPECT_NE(reason.find("tunnelled through the paddle"), std::string::npos) << reason;
}

INSTANTIATE_TEST_SUITE_P(BothModes, VariantBallLost, ::testing::Values(PhysicsMode::kFull, PhysicsMode::kIdeal));

}  // namespace
}  // namespace wiper::physics

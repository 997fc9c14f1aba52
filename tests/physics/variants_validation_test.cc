// Impossible physics is refused before anything runs (ParameterError naming
// the parameter), and advance() refuses a span that is not whole steps.
#include <gtest/gtest.h>

#include <functional>

#include "core/parameter_error.h"
#include "physics/variant_plants.h"

namespace wiper::physics {
namespace {

void expect_refused(const std::function<void()>& build, const std::string& name) {
  try {
    build();
    ADD_FAILURE() << "accepted; expected a refusal of " << name;
  } catch (const ParameterError& error) {
    EXPECT_EQ(error.name(), name) << error.what();
  }
}

void expect_wedge_refused(const std::function<void(SquareWedgePhysicsConfig&)>& edit, const std::string& name) {
  SquareWedgePhysicsConfig config;
  edit(config);
  expect_refused([&] { make_square_wedge_physics_plant(config); }, name);
}

void expect_ball_refused(const std::function<void(BallPhysicsConfig&)>& edit, const std::string& name) {
  BallPhysicsConfig config;
  edit(config);
  expect_refused([&] { make_ball_physics_plant(config); }, name);
}

TEST(VariantValidation, DefaultsAreAccepted) {
  EXPECT_NO_THROW(make_square_wedge_physics_plant({}));
  EXPECT_NO_THROW(make_ball_physics_plant({}));
}

TEST(VariantValidation, SquareWedgeRefusesImpossiblePhysics) {
  expect_wedge_refused([](auto& c) { c.contact.restitution = 1.2; }, "contact.restitution");
  expect_wedge_refused([](auto& c) { c.contact.friction = -0.1; }, "contact.friction");
  expect_wedge_refused([](auto& c) { c.puck.mass_kg = 0; }, "puck.mass");
  expect_wedge_refused([](auto& c) { c.edge.mass_kg = -1; }, "edge.mass");
  expect_wedge_refused([](auto& c) { c.edge.width_m = 0; }, "edge.width");
  expect_wedge_refused([](auto& c) { c.step_s = 0; }, "step");
  expect_wedge_refused([](auto& c) { c.step_s = 0.02; }, "step");
  expect_wedge_refused([](auto& c) { c.motor.servo_gain_per_s = 600; }, "motor.servo_gain * step");
  expect_wedge_refused([](auto& c) { c.table.incline_rad = 1.6; }, "table.incline");
  // 1 kg edges weigh 1.8 N along their normals on the 15 deg table.
  expect_wedge_refused([](auto& c) { c.motor.force_limit_N = 1.0; }, "motor.force_limit");
  expect_wedge_refused([](auto& c) { c.edges[1].position = 0.7; }, "edges.left.position");
  expect_wedge_refused([](auto& c) { c.edge_max_m = c.edge_min_m; }, "edge_max");
  // A centre 2 cm from the right face, inside the 3 cm radius.
  expect_wedge_refused([](auto& c) { c.puck_position_m = {0.2, 0.2 + 0.02 * std::sqrt(2.0)}; }, "puck.position");
  expect_wedge_refused([](auto& c) { c.puck_velocity_mps.x() = NAN; }, "puck.velocity");
}

TEST(VariantValidation, IdealModeDoesNotNeedAStrongMotor) {
  SquareWedgePhysicsConfig config;
  config.mode = physics::PhysicsMode::kIdeal;
  config.motor.force_limit_N = 1.0;
  EXPECT_NO_THROW(make_square_wedge_physics_plant(config));
}

TEST(VariantValidation, BallRefusesImpossiblePhysics) {
  expect_ball_refused([](auto& c) { c.restitution = -0.1; }, "restitution");
  expect_ball_refused([](auto& c) { c.g_mps2 = 0; }, "g");
  expect_ball_refused([](auto& c) { c.ball.radius_m = 0; }, "ball.radius");
  expect_ball_refused([](auto& c) { c.paddle.height_m = 0; }, "paddle.height");
  expect_ball_refused([](auto& c) { c.motor.force_limit_N = 9.0; }, "motor.force_limit");  // a 1 kg paddle weighs 9.81 N
  expect_ball_refused([](auto& c) { c.ball_height_m = 0.01; }, "ball_height");  // through the paddle
  expect_ball_refused([](auto& c) { c.ball_height_m = 20; }, "ball_height");    // beyond the escape height
  expect_ball_refused([](auto& c) { c.paddle_start.position = -0.6; }, "paddle_start.position");
}

TEST(VariantValidation, AdvanceRefusesPartialSteps) {
  auto plant = make_ball_physics_plant({});
  std::vector<TrueImpact> impacts;
  EXPECT_THROW(plant->advance(0.0015, {}, impacts), ParameterError);
  EXPECT_THROW(plant->advance(-0.001, {}, impacts), ParameterError);
  EXPECT_EQ(plant->advance(0.002, {}, impacts), PlantStatus::kRunning);
  EXPECT_DOUBLE_EQ(plant->time_s(), 0.002);
}

}  // namespace
}  // namespace wiper::physics

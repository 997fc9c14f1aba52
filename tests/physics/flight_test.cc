// Free flight on the incline against the parabola, and model validation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/parameter_error.h"
#include "physics/refining_world.h"

namespace wiper::physics {
namespace {

ArmCommand hold() { return ArmCommand{}; }

TEST(Flight, MatchesTheParabolaWithTheHalfStepFix) {
  PhysicsModel model;  // 15 deg table, 1 kHz
  const ObjectState start{{0.0, 0.25}, {0.1, 1.2}, 0.0};
  RefiningWorld world(model, 0.0, start, {});
  std::vector<ImpactRecord> impacts;
  const double g = model.plane_gravity_mps2();
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    world.step(hold(), 0.0, impacts);
    const double t = world.time_s();
    const Eigen::Vector2d exact = start.position + start.velocity * t + Eigen::Vector2d(0, -g * t * t / 2);
    worst = std::max(worst, (world.object().position - exact).norm());
  }
  std::printf("free flight: worst position error over 1 s %.3g m\n", worst);
  // The bias without the half-step fix would be 1.27 mm after 1 s.
  EXPECT_LT(worst, 1e-4);
  EXPECT_LT(worst, 1e-9);
  EXPECT_TRUE(impacts.empty());
  EXPECT_NEAR(world.object().velocity.y(), 1.2 - g * 1.0, 1e-9);
}

TEST(Model, RefusesImpossiblePhysics) {
  PhysicsModel model;
  EXPECT_NO_THROW(model.validate());
  model.contact.restitution = 1.2;
  EXPECT_THROW(model.validate(), ParameterError);
  model = {};
  model.puck.mass_kg = -1;
  EXPECT_THROW(model.validate(), ParameterError);
  model = {};
  model.theta_rad = 1.6;  // 91.7 deg
  EXPECT_THROW(model.validate(), ParameterError);
  model = {};
  model.motor.servo_gain_per_s = 600;  // Kp dt = 0.6
  EXPECT_THROW(model.validate(), ParameterError);
  EXPECT_THROW(RefiningWorld(model, 0, {}, {}), ParameterError);
}

}  // namespace
}  // namespace wiper::physics

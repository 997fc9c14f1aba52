// Same inputs, same bytes: two runs of each full-mode world (friction, finite
// masses, servos, a sinusoid on the plates) give bit-identical impacts and end
// states.
#include <gtest/gtest.h>

#include <cstring>
#include <numbers>

#include "physics/ball_physics_plant.h"
#include "physics/square_wedge_physics_plant.h"
#include "variant_harness.h"

namespace wiper::physics {
namespace {

using testing::sinusoid;

bool same_bytes(const TrueImpact& a, const TrueImpact& b) {
  const double x[] = {a.t_s, a.contact_position, a.normal_velocity_before, a.normal_velocity_after,
                      a.arm_position, a.arm_velocity};
  const double y[] = {b.t_s, b.contact_position, b.normal_velocity_before, b.normal_velocity_after,
                      b.arm_position, b.arm_velocity};
  return a.arm == b.arm && std::memcmp(x, y, sizeof x) == 0;
}

bool same_bytes(const PlantSnapshot& a, const PlantSnapshot& b) {
  const double x[] = {a.t_s, a.x_m, a.y_m, a.vx_mps, a.vy_mps, a.spin_rad, a.arm_position[0]};
  const double y[] = {b.t_s, b.x_m, b.y_m, b.vx_mps, b.vy_mps, b.spin_rad, b.arm_position[0]};
  return std::memcmp(x, y, sizeof x) == 0;
}

struct Run {
  testing::Drive drive;
  PlantSnapshot end;
};

Run wedge_run() {
  SquareWedgePhysicsConfig config;
  config.puck_position_m = testing::from_heights(0.12, 0.25);
  config.puck_velocity_mps = {0.3, 0.0};
  const double omega = 2 * std::numbers::pi / 0.8;
  config.edges[0] = {0.0, 0.02 * omega};
  config.edges[1] = {0.0, -0.02 * omega};
  SquareWedgePhysicsPlant plant(config);
  const auto command = [omega](double t) {
    ArmCommand c;
    c.arms[0] = sinusoid(0.02, omega, 0, t);
    c.arms[1] = sinusoid(0.02, omega, std::numbers::pi, t);
    return c;
  };
  Run run{testing::drive(plant, command, 1000000, 4000), {}};
  run.end = plant.snapshot();
  return run;
}

Run ball_run() {
  BallPhysicsConfig config;
  const double omega = 4 * std::numbers::pi;
  config.paddle_start = {0.0, 0.05 * omega};
  BallPhysicsPlant plant(config);
  const auto command = [omega](double t) {
    ArmCommand c;
    c.arms[0] = sinusoid(0.05, omega, 0, t);
    return c;
  };
  Run run{testing::drive(plant, command, 1000000, 4000), {}};
  run.end = plant.snapshot();
  return run;
}

void expect_identical(const Run& a, const Run& b) {
  ASSERT_GT(a.drive.impacts.size(), 4u);  // the runs do juggle
  ASSERT_EQ(a.drive.impacts.size(), b.drive.impacts.size());
  for (std::size_t k = 0; k < a.drive.impacts.size(); ++k)
    EXPECT_TRUE(same_bytes(a.drive.impacts[k], b.drive.impacts[k])) << k;
  EXPECT_TRUE(same_bytes(a.end, b.end));
}

TEST(VariantDeterminism, SquareWedgeTwoRunsIdentical) { expect_identical(wedge_run(), wedge_run()); }
TEST(VariantDeterminism, BallTwoRunsIdentical) { expect_identical(ball_run(), ball_run()); }

}  // namespace
}  // namespace wiper::physics

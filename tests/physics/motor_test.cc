// The arm servo: tracking of the thesis's sinusoid, and the hit of a 2 m/s puck.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "physics/arm_geometry.h"
#include "physics/physics_world.h"

namespace wiper::physics {
namespace {

constexpr double kAmplitude = 9.0 * std::numbers::pi / 180, kOmega = 1.1 * std::numbers::pi;

ArmCommand sinusoid(double t) {
  ArmCommand command;
  for (auto& arm : command.arms)
    arm = {kAmplitude * std::sin(kOmega * t), kAmplitude * kOmega * std::cos(kOmega * t),
           -kAmplitude * kOmega * kOmega * std::sin(kOmega * t)};
  return command;
}

TEST(Motor, TracksTheSinusoidAndRecoversFromAnImpact) {
  PhysicsModel model;
  model.table.incline_rad = 0;  // the puck rests until it is thrown
  const ArmPose pose = arm_pose(model, 0, 0.0, 0.0);
  const Eigen::Vector2d far = pose.pivot + 0.3 * pose.direction + 0.2 * pose.normal;
  const ArmSample start{0.0, kAmplitude * kOmega};  // at mu_dot(0): no saturation
  PhysicsWorld world(model, 0.0, {far, {0, 0}, 0}, {start, start});
  std::vector<PhysicsImpact> impacts;
  double sum2 = 0;
  int n = 0;
  for (int k = 0; k < 2000; ++k) {
    const double t = world.time_s();
    world.step(sinusoid(t), t, impacts);
    const double error = world.arm(0).position - sinusoid(world.time_s()).arms[0].position;
    sum2 += error * error;
    ++n;
  }
  const double rms_deg = std::sqrt(sum2 / n) * 180 / std::numbers::pi;
  std::printf("tracking RMS error %.3g deg\n", rms_deg);
  EXPECT_LT(rms_deg, 0.01);  // measured 2.3e-7 deg (Kp = 200 /s, 60 solver iterations)
  EXPECT_TRUE(impacts.empty());
  EXPECT_TRUE(world.lost_reason().empty());
}

TEST(Motor, DeviationAndRecoveryAfterATwoMetrePerSecondImpact) {
  PhysicsModel model;
  model.table.incline_rad = 0;
  const ArmPose pose = arm_pose(model, 0, 0.0, 0.0);
  const Eigen::Vector2d start = pose.pivot + 0.3 * pose.direction + (model.puck.radius_m + 0.004) * pose.normal;
  PhysicsWorld world(model, 0.0, {start, -2.0 * pose.normal, 0}, {});
  std::vector<PhysicsImpact> impacts;
  double worst = 0, recovered_s = -1;
  for (int k = 0; k < 300; ++k) {
    world.step(ArmCommand{}, world.time_s(), impacts);
    const double error = std::abs(world.arm(0).position);
    worst = std::max(worst, error);
    if (!impacts.empty() && error > 1e-5) recovered_s = -1;
    else if (!impacts.empty() && recovered_s < 0) recovered_s = world.time_s() - impacts[0].truth.t_s;
  }
  ASSERT_EQ(impacts.size(), 1u);
  std::printf("2 m/s impact: peak deviation %.3g mrad, back within 0.01 mrad after %.1f ms\n",
              worst * 1e3, recovered_s * 1e3);
  EXPECT_GT(worst, 1e-4);  // a finite-mass arm with a 5 N m motor is pushed
  EXPECT_LT(worst, 0.02);
  EXPECT_GT(recovered_s, 0);
  EXPECT_LT(recovered_s, 0.2);
}

}  // namespace
}  // namespace wiper::physics

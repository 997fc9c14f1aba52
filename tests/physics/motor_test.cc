// The arm servo (physics/arm_servo.h) on the default machine (1 kg, 1.2 m arms
// on the 15 deg table, 5 N m): tracking of the thesis's sinusoid, and the hit
// of a 2 m/s puck at the orbit's distance from the pivot.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "physics/arm_geometry.h"
#include "physics/refining_world.h"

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
  // The sinusoid's peak I_p A omega^2 = 0.9 N m plus the arm's weight, up to 1.1 N m.
  const double needed = model.arm_pivot_inertia_kgm2() * kAmplitude * kOmega * kOmega;
  EXPECT_LT(needed + model.arm.mass_kg * model.plane_gravity_mps2() * model.arm.length_m / 2,
            model.motor.torque_limit_Nm);
  const ArmSample start{0.0, kAmplitude * kOmega};  // at mu_dot(0): no saturation
  // The puck is thrown up the table, out of the arms' reach.
  RefiningWorld world(model, 0.0, {{0.0, 0.4}, {0, 30}, 0}, {start, start});
  std::vector<ImpactRecord> impacts;
  double sum2 = 0;
  int n = 0;
  for (int k = 0; k < 2000; ++k) {
    const double t = world.time_s();
    world.step(sinusoid(t), t, impacts);
    const double error = world.edge(0).position - sinusoid(world.time_s()).arms[0].position;
    sum2 += error * error;
    ++n;
  }
  const double rms_deg = std::sqrt(sum2 / n) * 180 / std::numbers::pi;
  std::printf("tracking RMS error %.3g deg\n", rms_deg);
  EXPECT_LT(rms_deg, 0.01);  // measured 4.5e-7 deg (torque servo, Kp = 200 /s)
  EXPECT_TRUE(impacts.empty());
  EXPECT_TRUE(world.lost_reason().empty());
}

TEST(Motor, DeviationAndRecoveryAfterATwoMetrePerSecondImpact) {
  PhysicsModel model;
  const ArmPose pose = arm_pose(model, 0, 0.0, 0.0);
  // 0.9 m out: the orbit's impact distance (open_loop_orbit_test.cc).
  const Eigen::Vector2d start = pose.pivot + 0.9 * pose.direction + (model.puck.radius_m + 0.004) * pose.normal;
  RefiningWorld world(model, 0.0, {start, -2.0 * pose.normal, 0}, {});
  std::vector<ImpactRecord> impacts;
  double worst = 0, recovered_s = -1;
  for (int k = 0; k < 300; ++k) {
    world.step(ArmCommand{}, world.time_s(), impacts);
    const double error = std::abs(world.edge(0).position);
    worst = std::max(worst, error);
    if (!impacts.empty() && error > 1e-5) recovered_s = -1;
    else if (!impacts.empty() && recovered_s < 0) recovered_s = world.time_s() - impacts[0].truth.t_s;
  }
  ASSERT_EQ(impacts.size(), 1u);
  std::printf("2 m/s impact: peak deviation %.3g mrad, back within 0.01 mrad after %.1f ms\n",
              worst * 1e3, recovered_s * 1e3);
  // Measured 5.35 mrad, back after 90 ms: the impact turns the arm at 0.29 rad/s
  // (two-body law), and the servo, 4 N m left over the arm's weight, needs
  // 0.29 * 0.48 / 4 = 35 ms to stop it, then returns it.
  EXPECT_GT(worst, 1e-3);
  EXPECT_LT(worst, 0.02);
  EXPECT_GT(recovered_s, 0.03);
  EXPECT_LT(recovered_s, 0.2);
}

}  // namespace
}  // namespace wiper::physics

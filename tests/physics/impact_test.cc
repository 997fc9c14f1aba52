// Impacts in the full world: realised restitution, the instant, one event per impact.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "physics/arm_geometry.h"
#include "physics/refining_world.h"

namespace wiper::physics {
namespace {

// Runs a puck thrown along -n at the right arm's point s = 0.3 m from `gap_m`
// away, the arm turning at `rate` rad/s; returns the impacts of 0.1 s.
struct Shot {
  std::vector<ImpactRecord> impacts;
  double exact_instant_s = 0;
};

Shot shoot(PhysicsModel model, double speed_mps, double rate_radps, double gap_m = 0.01) {
  const ArmPose pose = arm_pose(model, 0, 0.0, 0.0);
  const double r = model.puck.radius_m;
  const Eigen::Vector2d start = pose.pivot + 0.3 * pose.direction + (r + gap_m) * pose.normal;
  const ObjectState puck{start, -speed_mps * pose.normal, 0.0};
  RefiningWorld world(model, 0.0, puck, {ArmSample{0.0, rate_radps}, ArmSample{0.0, 0.0}});
  Shot shot;
  const Eigen::Vector2d a(0, -model.plane_gravity_mps2());
  // The exact instant: bisection on the gap along the parabola, the arm at rate.
  double lo = 0, hi = 0.5;
  for (int i = 0; i < 200; ++i) {
    const double t = 0.5 * (lo + hi);
    const Eigen::Vector2d p = start + puck.velocity * t + a * (t * t / 2);
    const double gap = surface_gap(arm_pose(model, 0, rate_radps * t, rate_radps), p, r);
    (gap > 0 ? lo : hi) = t;
  }
  shot.exact_instant_s = hi;
  for (int k = 0; k < 150; ++k) {
    ArmCommand command;
    command.arms[0] = {rate_radps * world.time_s(), rate_radps, 0.0};
    world.step(command, world.time_s(), shot.impacts);
  }
  return shot;
}

double realised_e(const ImpactRecord& impact) {
  return -impact.truth.normal_velocity_after / impact.truth.normal_velocity_before;
}

TEST(Impact, RealisedRestitutionAgainstAStaticArm) {
  PhysicsModel model;
  for (double speed : {0.05, 0.2, 1.0, 3.0, 5.0}) {
    const Shot shot = shoot(model, speed, 0.0);
    ASSERT_EQ(shot.impacts.size(), 1u) << speed;
    const double e = realised_e(shot.impacts[0]);
    std::printf("static arm  v=%.2f m/s: e=%.6f  instant error %.3g s\n", speed, e,
                shot.impacts[0].truth.t_s - shot.exact_instant_s);
    EXPECT_NEAR(e, 0.7, 0.007) << speed;
    EXPECT_NEAR(shot.impacts[0].truth.t_s, shot.exact_instant_s, 1e-5) << speed;
  }
}

TEST(Impact, RealisedRestitutionAgainstAMovingArm) {
  PhysicsModel model;
  for (double speed : {0.2, 1.0, 5.0}) {
    for (double rate : {-0.2, 1.0}) {  // the contact point moves at 0.3 * rate m/s
      const Shot shot = shoot(model, speed, rate);
      ASSERT_EQ(shot.impacts.size(), 1u) << speed << " " << rate;
      const double e = realised_e(shot.impacts[0]);
      std::printf("moving arm v=%.2f m/s rate=%.1f: e=%.6f  instant error %.3g s\n", speed, rate, e,
                  shot.impacts[0].truth.t_s - shot.exact_instant_s);
      EXPECT_NEAR(e, 0.7, 0.007) << speed << " " << rate;
    }
  }
}

TEST(Impact, InstantWithinTenMicrosecondsInIdealMode) {
  PhysicsModel model;
  model.mode = PhysicsMode::kIdeal;
  for (double speed : {0.1, 2.0}) {
    const Shot shot = shoot(model, speed, 0.7);
    ASSERT_EQ(shot.impacts.size(), 1u);
    EXPECT_NEAR(shot.impacts[0].truth.t_s, shot.exact_instant_s, 1e-5);
    EXPECT_NEAR(realised_e(shot.impacts[0]), 0.7, 1e-9);
  }
}

}  // namespace
}  // namespace wiper::physics

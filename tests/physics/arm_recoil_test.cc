// A finite-mass arm recoils: the restitution of the puck against the arm's
// COMMANDED motion is the two-body one, not e. An impulse J at distance r from
// the pivot on an arm of inertia I_p about the pivot acts as on a mass
// M = I_p / r^2, so the puck leaves a resting arm at
//   e_eff = (1 + e) M / (m + M) - 1
// of its approach speed, and the arm turns back at r J / I_p. The torque servo
// (ServoKind::kTorque) cannot act inside the impact's step, so this holds at
// every speed; Bullet's velocity motor (kVelocity) acts inside the contact
// solve and absorbs up to torque_limit * step of the impact's angular impulse.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "physics/arm_geometry.h"
#include "physics/refining_world.h"

namespace wiper::physics {
namespace {

struct Recoil {
  double e_eff = 0;          // puck's normal speed after / before, arm at rest before
  double arm_rate = 0;       // intrinsic, at the end of the impact's step
  double impulse_Ns = 0;     // on the puck, along the arm's normal
};

Recoil hit(PhysicsModel model, double speed, double r) {
  model.table.incline_rad = 0;  // no weight on the arm: the servo is idle before the hit
  model.contact.friction = 0;
  const ArmPose pose = arm_pose(model, 0, 0.0, 0.0);
  const Eigen::Vector2d start =
      pose.pivot + r * pose.direction + (model.puck.radius_m + 0.4 * speed * model.step_s) * pose.normal;
  RefiningWorld world(model, 0.0, {start, -speed * pose.normal, 0}, {});
  std::vector<ImpactRecord> impacts;
  while (impacts.empty() && world.time_s() < 0.1) world.step(ArmCommand{}, world.time_s(), impacts);
  EXPECT_EQ(impacts.size(), 1u);
  if (impacts.empty()) return {};
  const double after = impacts[0].after.velocity.dot(pose.normal);
  return {after / speed, world.edge(0).velocity, model.puck.mass_kg * (after + speed)};
}

double two_body_e(const PhysicsModel& model, double r) {
  const double arm_mass_at_r = model.arm_pivot_inertia_kgm2() / (r * r);
  return (1 + model.contact.restitution) * arm_mass_at_r / (model.puck.mass_kg + arm_mass_at_r) - 1;
}

TEST(ArmRecoil, TorqueServoGivesTheTwoBodyRestitutionAtEverySpeed) {
  for (double arm_mass : {1.0, 4.0}) {
    PhysicsModel model;
    model.arm.mass_kg = arm_mass;
    for (double r : {0.3, 0.9}) {
      for (double speed : {0.05, 0.5, 2.0, 5.0}) {
        const Recoil got = hit(model, speed, r);
        std::printf("arm %.0f kg, r %.1f m, %.2f m/s: e_eff %.5f (two-body %.5f), arm rate %.5f rad/s\n",
                    arm_mass, r, speed, got.e_eff, two_body_e(model, r), got.arm_rate);
        EXPECT_NEAR(got.e_eff, two_body_e(model, r), 1e-4);
        // Angular momentum: the arm takes r J, and turns outward (intrinsic < 0).
        EXPECT_NEAR(got.arm_rate, -r * got.impulse_Ns / model.arm_pivot_inertia_kgm2(),
                    1e-3 * std::abs(got.arm_rate));
      }
    }
  }
  // The thesis's orbit on the default machine: 0.563 instead of 0.7.
  EXPECT_NEAR(two_body_e(PhysicsModel{}, 0.918), 0.563, 1e-3);
}

TEST(ArmRecoil, VelocityMotorAbsorbsImpactsUnderItsImpulseCap) {
  PhysicsModel model;
  model.motor.servo = ServoKind::kVelocity;
  const double r = 0.9;
  // 0.05 m/s gives r J = 0.004 N m s, under the 5 N m x 1 ms cap: the arm acts
  // as infinitely massive. At 2 m/s (0.13 N m s) the cap is a small correction.
  const Recoil slow = hit(model, 0.05, r), fast = hit(model, 2.0, r);
  std::printf("velocity motor: 0.05 m/s e_eff %.4f, 2 m/s e_eff %.4f (two-body %.4f)\n", slow.e_eff,
              fast.e_eff, two_body_e(model, r));
  EXPECT_NEAR(slow.e_eff, model.contact.restitution, 2e-3);
  EXPECT_GT(fast.e_eff, two_body_e(model, r) + 1e-3);
  EXPECT_LT(fast.e_eff, two_body_e(model, r) + 0.05);
}

}  // namespace
}  // namespace wiper::physics

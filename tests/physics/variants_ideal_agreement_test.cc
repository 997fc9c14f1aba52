// Ideal mode against the analytic plants (analytic/plants.h), driven by the
// same per-tick commands from the same start (the point model's start: the
// object's centre minus its radius along each normal): impact times, arms and
// normal velocities over 30 impacts, on period-one orbits (Sections 3.2, 5.2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "analytic/ball_exact.h"
#include "analytic/ball_orbits.h"
#include "analytic/plants.h"
#include "physics/ball_physics_plant.h"
#include "physics/square_wedge_physics_plant.h"
#include "variant_harness.h"

namespace wiper::physics {
namespace {

using testing::from_heights;
using testing::sinusoid;

constexpr std::size_t kImpacts = 30;
constexpr double kGamma = 0.9;  // A omega^2 / g: a stable period-one orbit at e = 0.7 (3.17)
// Both plants start this long after an impact, in free flight: a start ON the
// plate would leave its first contact to rounding (analytic::BallPlant counts a
// gap of -1e-17 m as an impact even when the ball separates).
constexpr double kAfterImpact_s = 0.1;

struct Flown {
  double height_m, velocity_mps;
};
Flown flown(double height_m, double velocity_mps, double g_mps2, double tau_s) {
  return {height_m + velocity_mps * tau_s - g_mps2 * tau_s * tau_s / 2, velocity_mps - g_mps2 * tau_s};
}

struct Agreement {
  double time_s = 0, velocity_mps = 0, arm_m = 0;
};

Agreement compare(const std::vector<TrueImpact>& physics, const std::vector<TrueImpact>& analytic) {
  Agreement worst;
  for (std::size_t k = 0; k < kImpacts; ++k) {
    const TrueImpact &p = physics[k], &a = analytic[k];
    EXPECT_EQ(p.arm, a.arm) << k;
    worst.time_s = std::max(worst.time_s, std::abs(p.t_s - a.t_s));
    worst.velocity_mps = std::max({worst.velocity_mps, std::abs(p.normal_velocity_before - a.normal_velocity_before),
                                   std::abs(p.normal_velocity_after - a.normal_velocity_after)});
    worst.arm_m = std::max({worst.arm_m, std::abs(p.arm_position - a.arm_position),
                            std::abs(p.arm_velocity - a.arm_velocity)});
  }
  return worst;
}

// Rounding alone separates the two (both find each impact in closed form):
// 1e-9 s and 1e-9 m/s leave a thousandfold margin over what is measured.
void expect_agreement(const Agreement& worst, const char* what) {
  std::printf("%s: %zu impacts, worst |dt| %.2e s, |dv| %.2e m/s, |d arm| %.2e\n", what, kImpacts, worst.time_s,
              worst.velocity_mps, worst.arm_m);
  EXPECT_LT(worst.time_s, 1e-9);
  EXPECT_LT(worst.velocity_mps, 1e-9);
  EXPECT_LT(worst.arm_m, 1e-9);
}

TEST(VariantIdealAgreement, BallOnItsPeriodOneOrbit) {
  analytic::BallModel model;
  const double omega = 4 * std::numbers::pi;  // a flight of 0.5 s
  const double amplitude = analytic::ball_amplitude_m(model, kGamma, omega);
  const analytic::BallOrbit orbit = analytic::period_n_orbit(model, amplitude, omega, 1);
  const double t0 = orbit.fixed_point.t_s + kAfterImpact_s;
  // 2% slow: a transient too.
  const Flown ball = flown(orbit.fixed_point.s_m, 0.98 * orbit.fixed_point.v_mps, model.g_mps2, kAfterImpact_s);

  BallPhysicsConfig physics;
  physics.mode = physics::PhysicsMode::kIdeal;
  physics.t0_s = t0;
  physics.ball_height_m = ball.height_m + physics.ball.radius_m;
  physics.ball_velocity_mps = ball.velocity_mps;
  physics.paddle_start = {sinusoid(amplitude, omega, 0, t0).position, sinusoid(amplitude, omega, 0, t0).velocity};
  BallPhysicsPlant physical(physics);

  analytic::BallPlantConfig exact;
  exact.t0_s = t0;
  exact.ball_height_m = point_model_start(physics).height_m;
  exact.ball_velocity_mps = point_model_start(physics).velocity_mps;
  exact.paddle_position_m = physics.paddle_start.position;
  analytic::BallPlant reference(exact);

  const auto command = [&](double t) {
    ArmCommand c;
    c.arms[0] = sinusoid(amplitude, omega, 0, t);
    return c;
  };
  const testing::Drive a = testing::drive(physical, command, kImpacts, 60000);
  // The same ticks for both: the physics reports an impact at the end of the
  // step after the one it happened in (its instant is still exact).
  const testing::Drive b = testing::drive(reference, command, 2 * kImpacts, a.ticks);
  ASSERT_GE(a.impacts.size(), kImpacts) << physical.lost_reason();
  ASSERT_GE(b.impacts.size(), kImpacts);
  expect_agreement(compare(a.impacts, b.impacts), "ball");
  const PlantSnapshot ps = physical.snapshot(), as = reference.snapshot();
  EXPECT_NEAR(ps.y_m, as.y_m + physics.ball.radius_m, 1e-9);
  EXPECT_NEAR(ps.vy_mps, as.vy_mps, 1e-9);
  EXPECT_NEAR(ps.arm_position[0], as.arm_position[0], 1e-12);
  // The orbit's flight, 2 pi / omega, once the transient has died.
  const double last_flight = a.impacts[kImpacts - 1].t_s - a.impacts[kImpacts - 2].t_s;
  EXPECT_NEAR(last_flight, 2 * std::numbers::pi / omega, 1e-4);
}

// Against the exact ball on the continuous sinusoid (analytic/ball_exact.h):
// the plant follows each tick's quadratic instead, which leaves the paddle off
// by at most A omega^3 dt^2 / 2 = 5.5e-5 m/s in rate and A omega^3 dt^3 / 6 =
// 1.9e-8 m in position; an impact passes (1 + e) times the rate error to the
// ball, and a 1e-4 m/s change of take-off speed moves the next impact by
// 2 dv / g = 2e-5 s. The stable orbit keeps these from growing.
TEST(VariantIdealAgreement, BallAgainstTheExactBallOnTheContinuousSinusoid) {
  analytic::BallModel model;
  const double omega = 4 * std::numbers::pi;
  const double amplitude = analytic::ball_amplitude_m(model, kGamma, omega);
  const analytic::BallOrbit orbit = analytic::period_n_orbit(model, amplitude, omega, 1);
  const double t0 = orbit.fixed_point.t_s + kAfterImpact_s;
  const Flown ball = flown(orbit.fixed_point.s_m, 0.98 * orbit.fixed_point.v_mps, model.g_mps2, kAfterImpact_s);
  const analytic::SinusoidalMotion paddle(amplitude, omega);
  const analytic::BallRun exact = analytic::run_ball_exact(model, paddle, {t0, ball.height_m, ball.velocity_mps},
                                                           static_cast<int>(kImpacts));
  ASSERT_TRUE(exact.completed(static_cast<int>(kImpacts)));

  BallPhysicsConfig physics;
  physics.mode = physics::PhysicsMode::kIdeal;
  physics.t0_s = t0;
  physics.ball_height_m = ball.height_m + physics.ball.radius_m;
  physics.ball_velocity_mps = ball.velocity_mps;
  physics.paddle_start = {paddle.at(t0).position, paddle.at(t0).velocity};
  BallPhysicsPlant plant(physics);
  const auto command = [&](double t) {
    ArmCommand c;
    c.arms[0] = sinusoid(amplitude, omega, 0, t);
    return c;
  };
  const testing::Drive run = testing::drive(plant, command, kImpacts, 60000);
  ASSERT_GE(run.impacts.size(), kImpacts) << plant.lost_reason();
  double worst_t = 0, worst_v = 0;
  for (std::size_t k = 0; k < kImpacts; ++k) {
    const TrueImpact& p = run.impacts[k];
    const analytic::BallStep& step = exact.steps[k];
    worst_t = std::max(worst_t, std::abs(p.t_s - step.next.t_s));
    worst_v = std::max({worst_v, std::abs(p.normal_velocity_before + p.arm_velocity - step.v_before_mps),
                        std::abs(p.normal_velocity_after + p.arm_velocity - step.next.v_mps)});
  }
  std::printf("ball against the exact ball on the sinusoid: worst |dt| %.2e s, |dv| %.2e m/s\n", worst_t, worst_v);
  EXPECT_LT(worst_t, 1e-4);
  EXPECT_LT(worst_v, 5e-4);
}

// Two period-one balls in anti-phase, one per edge (Fig. 5.4): the wedge's
// period-one orbit. The right edge's ball leaves its fixed point 1% fast, the
// left's is at its apex then.
TEST(VariantIdealAgreement, SquareWedgeOnItsPeriodOneOrbit) {
  SquareWedgePhysicsConfig physics;
  physics.mode = physics::PhysicsMode::kIdeal;
  analytic::BallModel axis;
  axis.g_mps2 = physics.plane_gravity_mps2() * testing::kCos45;
  const double omega = 2 * std::numbers::pi / 0.8;  // flights of 0.8 s along each axis
  const double amplitude = analytic::ball_amplitude_m(axis, kGamma, omega);
  const analytic::BallOrbit orbit = analytic::period_n_orbit(axis, amplitude, omega, 1);
  const double t0 = orbit.fixed_point.t_s + kAfterImpact_s, s = orbit.fixed_point.s_m;
  const double v = 1.01 * orbit.fixed_point.v_mps, r = physics.puck.radius_m;
  const Flown right = flown(s, v, axis.g_mps2, kAfterImpact_s);
  const Flown left = flown(s + v * v / (2 * axis.g_mps2), 0.0, axis.g_mps2, kAfterImpact_s);
  physics.t0_s = t0;
  physics.puck_position_m = from_heights(right.height_m + r, left.height_m + r);
  physics.puck_velocity_mps = from_heights(right.velocity_mps, left.velocity_mps);
  const auto command = [&](double t) {
    ArmCommand c;
    c.arms[0] = sinusoid(amplitude, omega, 0, t);
    c.arms[1] = sinusoid(amplitude, omega, -std::numbers::pi, t);
    return c;
  };
  const ArmCommand start = command(t0);
  for (int i = 0; i < 2; ++i)
    physics.edges[static_cast<std::size_t>(i)] = {start.arms[static_cast<std::size_t>(i)].position,
                                                  start.arms[static_cast<std::size_t>(i)].velocity};
  SquareWedgePhysicsPlant physical(physics);

  analytic::SquareWedgePlantConfig exact;
  exact.g_mps2 = physics.plane_gravity_mps2();
  exact.restitution = physics.contact.restitution;
  exact.t0_s = t0;
  const auto point = point_model_start(physics);
  for (int i = 0; i < 2; ++i) {
    exact.height_m[i] = point[static_cast<std::size_t>(i)].height_m;
    exact.velocity_mps[i] = point[static_cast<std::size_t>(i)].velocity_mps;
  }
  analytic::SquareWedgePlant reference(exact);

  const testing::Drive a = testing::drive(physical, command, kImpacts, 60000);
  // The same ticks for both: the physics reports an impact at the end of the
  // step after the one it happened in (its instant is still exact).
  const testing::Drive b = testing::drive(reference, command, 2 * kImpacts, a.ticks);
  ASSERT_GE(a.impacts.size(), kImpacts) << physical.lost_reason();
  ASSERT_GE(b.impacts.size(), kImpacts);
  expect_agreement(compare(a.impacts, b.impacts), "square wedge");
  // Alternating edges, each hit once per 0.8 s.
  for (std::size_t k = 1; k < kImpacts; ++k) EXPECT_NE(a.impacts[k].arm, a.impacts[k - 1].arm) << k;
  // The snapshots agree too, once the radius is put back along both normals.
  const PlantSnapshot ps = physical.snapshot(), as = reference.snapshot();
  EXPECT_NEAR(ps.x_m, as.x_m, 1e-9);
  EXPECT_NEAR(ps.y_m, as.y_m + std::sqrt(2.0) * r, 1e-9);
  EXPECT_NEAR(ps.vx_mps, as.vx_mps, 1e-9);
  EXPECT_NEAR(ps.vy_mps, as.vy_mps, 1e-9);
}

}  // namespace
}  // namespace wiper::physics

// Full mode: finite-mass plates on force-limited velocity servos. The impact
// is a two-body collision (momentum kept, Newton's e on the relative speed),
// the servo tracks the command and recovers from an impact, and heavy plates
// with strong motors approach the ideal mode.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "physics/ball_physics_plant.h"
#include "physics/square_wedge_physics_plant.h"
#include "variant_harness.h"

namespace wiper::physics {
namespace {

using testing::from_heights;
using testing::sinusoid;

ArmCommand hold() { return {}; }

TEST(VariantFullMode, SquareWedgeImpactIsATwoBodyCollision) {
  SquareWedgePhysicsConfig config;
  config.contact.friction = 0;
  const double m = config.puck.mass_kg, M = config.edge.mass_kg, e = config.contact.restitution;
  config.puck_position_m = from_heights(0.04, 0.3);
  config.puck_velocity_mps = from_heights(-2.0, 0.0);
  SquareWedgePhysicsPlant plant(config);
  std::vector<TrueImpact> impacts;
  while (impacts.empty() && plant.time_s() < 0.1) plant.advance(plant.time_s() + 1e-3, hold(), impacts);
  ASSERT_EQ(impacts.size(), 1u);
  // At the end of the tick that reported it, the servo has not acted yet (it
  // planned its force on the pre-impact rate): the edge moves at its recoil.
  const double approach = -impacts[0].normal_velocity_before;
  const double recoil = -(1 + e) * m * approach / (m + M);  // outward: negative intrinsic rate
  const double rate = plant.measure_arms().arms[0].velocity;
  const ImpactRecord& record = plant.impact_records()[0];
  const double puck_change = (record.after.velocity - record.before.velocity).dot(Eigen::Vector2d(-1, 1).normalized());
  std::printf("approach %.6f m/s: edge recoil %.6f m/s (two-body %.6f), momentum residue %.2e N s\n", approach,
              rate, recoil, m * puck_change + M * rate);
  EXPECT_NEAR(rate / recoil, 1.0, 0.01);
  EXPECT_NEAR(m * puck_change + M * rate, 0.0, 1e-3 * m * approach);
  EXPECT_NEAR(testing::realised_restitution(impacts[0]), e, 0.007);
}

// The servo on a 2 cm, 1.25 Hz sinusoid; then a 3 m/s ball hits the paddle.
TEST(VariantFullMode, BallPaddleServoTracksAndRecovers) {
  BallPhysicsConfig config;
  const double amplitude = 0.02, omega = 2.5 * std::numbers::pi;
  config.paddle_start = {0.0, amplitude * omega};
  config.ball_height_m = 1.5;  // first impact after about 0.5 s
  config.ball_velocity_mps = 0;
  BallPhysicsPlant plant(config);
  double sum_sq = 0, peak_after = 0, last_off = 0;
  long samples = 0;
  std::vector<TrueImpact> impacts;
  double t_hit = -1;
  for (long k = 1; k <= 1500 && plant.lost_reason().empty(); ++k) {
    ArmCommand c;
    c.arms[0] = sinusoid(amplitude, omega, 0, plant.time_s());
    plant.advance(static_cast<double>(k) * 1e-3, c, impacts);
    const double error = plant.measure_arms().arms[0].position - sinusoid(amplitude, omega, 0, plant.time_s()).position;
    if (impacts.empty()) {
      sum_sq += error * error;
      ++samples;
    } else {
      if (t_hit < 0) t_hit = impacts[0].t_s;
      if (plant.time_s() < t_hit + 0.2) peak_after = std::max(peak_after, std::abs(error));
      if (plant.time_s() < t_hit + 0.2 && std::abs(error) > 1e-5) last_off = plant.time_s();
    }
  }
  ASSERT_FALSE(impacts.empty());
  const double rms = std::sqrt(sum_sq / static_cast<double>(samples));
  // The paddle recoils at u = (1 + e) m A / (m + M); the servo, planning on the
  // pre-impact rate, lets it run one more step, then brakes at its force limit
  // less the paddle's weight: a travel of at most u dt + u^2 / (2 a).
  const double m = config.ball.mass_kg, M = config.paddle.mass_kg, e = config.restitution;
  const double u = (1 + e) * m * -impacts[0].normal_velocity_before / (m + M);
  const double braking = (config.motor.force_limit_N - M * config.g_mps2) / M;
  const double travel = u * 1e-3 + u * u / (2 * braking);
  std::printf("servo RMS error before the impact %.3e m over %ld ticks; after a %.2f m/s impact: peak %.3e m "
              "(bound %.3e m), within 10 um after %.1f ms\n", rms, samples, -impacts[0].normal_velocity_before,
              peak_after, travel, (last_off - t_hit) * 1e3);
  EXPECT_LT(rms, 1e-6);
  EXPECT_GT(peak_after, 0.5 * travel);  // the impact does push the paddle...
  EXPECT_LT(peak_after, travel);        // ...no farther than a saturated servo allows
  EXPECT_LT(last_off - t_hit, 0.1);     // and it is back within 10 um in 0.1 s
}

// Edges 2 10^6 times the puck's mass with strong motors: the full mode's
// impacts approach the ideal mode's. Each impact still gives the edge a recoil
// of (1 + e) m / (m + M) times the approach speed (8.5e-7 here), which the
// puck's later impacts inherit; 500 kg edges left 1.4e-4 m/s per impact.
TEST(VariantFullMode, HeavyEdgesApproachTheIdealMode) {
  SquareWedgePhysicsConfig config;
  config.contact.friction = 0;
  config.edge.mass_kg = 1e5;
  config.motor.force_limit_N = 1e9;
  config.puck_position_m = from_heights(0.15, 0.25);
  config.puck_velocity_mps = from_heights(-0.5, 0.4);
  SquareWedgePhysicsPlant full(config);
  config.mode = physics::PhysicsMode::kIdeal;
  SquareWedgePhysicsPlant ideal(config);
  const auto still = [](double) { return hold(); };
  const testing::Drive a = testing::drive(full, still, 8, 10000);
  const testing::Drive b = testing::drive(ideal, still, 8, 10000);
  ASSERT_EQ(a.impacts.size(), 8u);
  ASSERT_EQ(b.impacts.size(), 8u);
  double worst_t = 0, worst_v = 0;
  for (std::size_t k = 0; k < 8; ++k) {
    EXPECT_EQ(a.impacts[k].arm, b.impacts[k].arm);
    worst_t = std::max(worst_t, std::abs(a.impacts[k].t_s - b.impacts[k].t_s));
    worst_v = std::max(worst_v, std::abs(a.impacts[k].normal_velocity_after - b.impacts[k].normal_velocity_after));
  }
  std::printf("1e5 kg edges against ideal, 8 impacts: worst |dt| %.2e s, |dv| %.2e m/s\n", worst_t, worst_v);
  EXPECT_LT(worst_t, 1e-4);
  EXPECT_LT(worst_v, 1e-5);
}

}  // namespace
}  // namespace wiper::physics

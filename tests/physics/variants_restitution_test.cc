// Realised restitution and the impact instant, one event per impact: puck
// shots at a sliding edge of the square wedge and ball drops on the paddle,
// static and moving plates, full and ideal modes, 0.05-5 m/s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "physics/ball_physics_plant.h"
#include "physics/square_wedge_physics_plant.h"
#include "variant_harness.h"

namespace wiper::physics {
namespace {

using physics::PhysicsMode;
using testing::from_heights;
using testing::realised_restitution;

constexpr double kGap_m = 0.01;  // the surface's start distance from the face
const double kSpeeds[] = {0.05, 0.2, 1.0, 3.0, 5.0};

// The first t > 0 with gap - w t - g t^2 / 2 = 0 (w the closing speed).
double exact_instant(double gap, double w, double g) {
  return 2 * gap / (w + std::sqrt(w * w + 2 * g * gap));
}

// A horizon that holds the first impact and not the second.
double horizon(double t_hit, double speed, double e, double g) {
  return t_hit + std::max(0.005, 0.5 * 2 * e * speed / g);
}

struct Shot {
  std::vector<ImpactRecord> records;
  double exact_instant_s = 0;
  double flight_error_m = 0;  // the object at the end against its exact flight from the impact
};

// The puck thrown along -n_r at the right edge (0.3 m up its face), the right
// edge moving at `rate` toward the puck's side (+ is into the wedge).
Shot shoot_wedge(PhysicsMode mode, double speed, double rate) {
  SquareWedgePhysicsConfig config;
  config.mode = mode;
  const double r = config.puck.radius_m, g_axis = testing::kCos45 * config.plane_gravity_mps2();
  config.puck_position_m = from_heights(r + kGap_m, 0.3);
  config.puck_velocity_mps = from_heights(-speed, 0.0);
  config.edges[0] = {0.0, rate};
  SquareWedgePhysicsPlant plant(config);
  Shot shot;
  shot.exact_instant_s = exact_instant(kGap_m, speed + rate, g_axis);
  const auto command = [rate](double t) {
    ArmCommand c;
    c.arms[0] = {rate * t, rate, 0.0};
    return c;
  };
  const double end = horizon(shot.exact_instant_s, speed, config.contact.restitution, g_axis);
  testing::drive(plant, command, 1000, static_cast<long>(std::ceil(end / 1e-3)));
  shot.records = plant.impact_records();
  if (!shot.records.empty()) {
    const ImpactRecord& hit = shot.records.front();
    const double tau = plant.time_s() - hit.truth.t_s;
    const Eigen::Vector2d a(0, -config.plane_gravity_mps2());
    const Eigen::Vector2d exact = hit.after.position + hit.after.velocity * tau + a * (tau * tau / 2);
    shot.flight_error_m = (plant.puck().position - exact).norm();
  }
  return shot;
}

// The ball thrown down at the paddle, the paddle rising at `rate`.
Shot drop_ball(PhysicsMode mode, double speed, double rate) {
  BallPhysicsConfig config;
  config.mode = mode;
  config.ball_height_m = config.ball.radius_m + kGap_m;
  config.ball_velocity_mps = -speed;
  config.paddle_start = {0.0, rate};
  BallPhysicsPlant plant(config);
  Shot shot;
  shot.exact_instant_s = exact_instant(kGap_m, speed + rate, config.g_mps2);
  const auto command = [rate](double t) {
    ArmCommand c;
    c.arms[0] = {rate * t, rate, 0.0};
    return c;
  };
  const double end = horizon(shot.exact_instant_s, speed, config.restitution, config.g_mps2);
  testing::drive(plant, command, 1000, static_cast<long>(std::ceil(end / 1e-3)));
  shot.records = plant.impact_records();
  if (!shot.records.empty()) {
    const ImpactRecord& hit = shot.records.front();
    const double tau = plant.time_s() - hit.truth.t_s;
    const double exact = hit.after.position.y() + hit.after.velocity.y() * tau - config.g_mps2 * tau * tau / 2;
    shot.flight_error_m = std::abs(plant.ball().position.y() - exact);
  }
  return shot;
}

void expect_one_impact_at_e(const Shot& shot, double e, const char* what, PhysicsMode mode, double speed,
                            double rate) {
  ASSERT_EQ(shot.records.size(), 1u) << what << " " << speed << " " << rate;
  const TrueImpact& hit = shot.records[0].truth;
  const double realised = realised_restitution(hit);
  std::printf("%-6s %-5s v=%.2f rate=%+.2f: e=%.6f  instant error %+.2e s  flight error %.1e m\n", what,
              mode == PhysicsMode::kFull ? "full" : "ideal", speed, rate, realised, hit.t_s - shot.exact_instant_s,
              shot.flight_error_m);
  EXPECT_NEAR(realised / e, 1.0, 0.01) << what << " " << speed << " " << rate;
  EXPECT_NEAR(hit.t_s, shot.exact_instant_s, 1e-9) << what << " " << speed << " " << rate;
  EXPECT_LT(shot.flight_error_m, 1e-9) << what << " " << speed << " " << rate;
}

TEST(VariantRestitution, SquareWedgeStaticEdge) {
  for (PhysicsMode mode : {PhysicsMode::kFull, PhysicsMode::kIdeal})
    for (double speed : kSpeeds) expect_one_impact_at_e(shoot_wedge(mode, speed, 0.0), 0.7, "wedge", mode, speed, 0.0);
}

TEST(VariantRestitution, SquareWedgeMovingEdge) {
  for (PhysicsMode mode : {PhysicsMode::kFull, PhysicsMode::kIdeal})
    for (double speed : {0.2, 1.0, 5.0})
      for (double rate : {-0.1, 0.3})
        expect_one_impact_at_e(shoot_wedge(mode, speed, rate), 0.7, "wedge", mode, speed, rate);
}

TEST(VariantRestitution, BallStaticPaddle) {
  for (PhysicsMode mode : {PhysicsMode::kFull, PhysicsMode::kIdeal})
    for (double speed : kSpeeds) expect_one_impact_at_e(drop_ball(mode, speed, 0.0), 0.7, "ball", mode, speed, 0.0);
}

TEST(VariantRestitution, BallMovingPaddle) {
  for (PhysicsMode mode : {PhysicsMode::kFull, PhysicsMode::kIdeal})
    for (double speed : {0.2, 1.0, 5.0})
      for (double rate : {-0.1, 0.5})
        expect_one_impact_at_e(drop_ball(mode, speed, rate), 0.7, "ball", mode, speed, rate);
}

}  // namespace
}  // namespace wiper::physics

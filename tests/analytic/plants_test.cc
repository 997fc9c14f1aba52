// The analytic plants behind the Plant interface agree with the models they
// wrap, when their arms are commanded along the motions those models take.

#include "analytic/plants.h"

#include <gtest/gtest.h>

#include <cmath>

#include "analytic/ball_exact.h"
#include "analytic/ball_orbits.h"
#include "analytic/motion.h"
#include "analytic/return_map.h"
#include "analytic/wedge_orbits.h"
#include "core/units.h"
#include "wedge_test_models.h"

namespace wiper::analytic {
namespace {

constexpr double kTick = 1e-3;

// Drives `plant` for `ticks` ticks with each arm sampled from `motions`
// (value, rate and acceleration at the tick: the quadratic feed-forward).
std::vector<TrueImpact> drive(Plant& plant, const Motion* motions[2], int arm_count, long ticks) {
  std::vector<TrueImpact> impacts;
  for (long k = 0; k < ticks; ++k) {
    const double t = plant.time_s();
    ArmCommand command;
    for (int i = 0; i < arm_count; ++i) {
      const MotionSample s = motions[i]->at(t);
      command.arms[i] = {s.position, s.velocity, s.acceleration};
    }
    if (plant.advance(t + kTick, command, impacts) != PlantStatus::kRunning) break;
  }
  return impacts;
}

TEST(BallPlant, MatchesTheClosedFormOnAPaddleAtRest) {
  BallPlantConfig config;
  config.model.restitution = 0.8;
  config.ball_height_m = 0.3;
  BallPlant plant(config);
  FixedMotion rest(0.0);
  const Motion* motions[2] = {&rest, &rest};
  const auto impacts = drive(plant, motions, 1, 2000);
  ASSERT_GE(impacts.size(), 4u);
  const double g = config.model.g_mps2;
  double t = std::sqrt(2.0 * 0.3 / g), v = std::sqrt(2.0 * g * 0.3);
  for (const TrueImpact& impact : impacts) {
    EXPECT_NEAR(impact.t_s, t, 1e-12);
    EXPECT_NEAR(impact.normal_velocity_before, -v, 1e-12);
    v *= 0.8;
    EXPECT_NEAR(impact.normal_velocity_after, v, 1e-12);
    t += 2.0 * v / g;
  }
}

// Commanded tick by tick along a sine, the paddle follows quadratic pieces that
// leave the sine by at most A omega^3 tick^3 / 6 in position and A omega^3
// tick^2 / 2 in velocity. From the same post-impact state, the plant's next
// impact and the exact model's (driven by the sine itself) agree to those bounds.
TEST(BallPlant, MatchesTheExactModelOnACommandedSine) {
  BallPlantConfig config;
  config.model.restitution = 0.5;
  const double amplitude = 0.013, omega = 30.0;
  const SinusoidalMotion paddle(amplitude, omega);
  // Start just after an impact near the stable period-one orbit (Gamma = 1.19).
  const BallState orbit = period_n_orbit(config.model, amplitude, omega, 1).fixed_point;
  config.t0_s = orbit.t_s;
  config.ball_height_m = config.paddle_position_m = orbit.s_m;
  config.ball_velocity_mps = 1.02 * orbit.v_mps;
  BallPlant plant(config);
  const Motion* motions[2] = {&paddle, &paddle};
  const auto impacts = drive(plant, motions, 1, 3000);
  ASSERT_GE(impacts.size(), 10u);
  const double w3 = omega * omega * omega;
  const double velocity_bound = (1.0 + 0.5) * amplitude * w3 * kTick * kTick / 2.0;
  BallState state{config.t0_s, config.ball_height_m, config.ball_velocity_mps};
  for (const TrueImpact& impact : impacts) {
    const BallStep step = step_ball_exact(config.model, paddle, state);
    ASSERT_EQ(step.event, BallEvent::kImpact);
    EXPECT_NEAR(impact.t_s, step.next.t_s, 1e-7);
    EXPECT_NEAR(impact.normal_velocity_after + impact.arm_velocity, step.next.v_mps, velocity_bound);
    state = {impact.t_s, impact.contact_position, impact.normal_velocity_after + impact.arm_velocity};
  }
}

TEST(SquareWedgePlant, EachEdgeIsABallUnderGOverRootTwo) {
  SquareWedgePlantConfig config;
  config.height_m[0] = 0.2;
  config.height_m[1] = 0.35;
  config.restitution = 0.9;
  SquareWedgePlant plant(config);
  FixedMotion rest(0.0);
  const Motion* motions[2] = {&rest, &rest};
  const auto impacts = drive(plant, motions, 2, 4000);
  const double g = config.g_mps2 / std::sqrt(2.0);
  double next[2] = {std::sqrt(2.0 * 0.2 / g), std::sqrt(2.0 * 0.35 / g)};
  double v[2] = {std::sqrt(2.0 * g * 0.2), std::sqrt(2.0 * g * 0.35)};
  ASSERT_GE(impacts.size(), 6u);
  double previous_t = 0;
  for (const TrueImpact& impact : impacts) {
    EXPECT_GE(impact.t_s, previous_t);  // merged in time order
    previous_t = impact.t_s;
    const int axis = impact.arm;
    EXPECT_NEAR(impact.t_s, next[axis], 1e-12) << "axis " << axis;
    v[axis] *= 0.9;
    next[axis] += 2.0 * v[axis] / g;
  }
}

// Commanded along the orbit's own sinusoids, the Wiper map plant stays on the
// period-one orbit of B~: every flight lasts pi / omega, every impact is at R*
// and mu* = 0 (6.62). Within the bounds of the quadratic hold: the arm's rate
// at impact is off by up to A omega^3 tick^2 / 2 = 3e-6 rad/s, 1e-5 of mu_dot*,
// which moves the orbit by as much.
TEST(WiperMapPlant, StaysOnThePeriodOneOrbitOfTheMap) {
  const WedgeModel model = test::wiper_wedge(40.0, 0.7);
  const double omega = 1.1 * kPi;
  const SinusoidalOrbit orbit = sinusoidal_orbit(model, Actuation::kRotational, {1, 1}, deg_to_rad(9.0), omega);
  const OrbitReturnMap map(model, orbit, 1);
  WiperMapPlantConfig config;
  config.model = model;
  config.start = orbit_state_right(orbit);
  WiperMapPlant plant(config);
  const Motion* motions[2] = {map.motions().right, map.motions().left};
  const auto impacts = drive(plant, motions, 2, 20000);
  ASSERT_GE(impacts.size(), 20u);
  double previous = config.start.t_s;
  for (size_t k = 0; k < impacts.size(); ++k) {
    EXPECT_EQ(impacts[k].arm, k % 2 == 0 ? 1 : 0);  // alternating, left first
    EXPECT_NEAR(impacts[k].t_s - previous, kPi / omega, 1e-5 * kPi / omega) << "impact " << k;
    EXPECT_NEAR(impacts[k].contact_position, orbit.kinematics.R * std::cos(model.theta_rad), 1e-5);
    EXPECT_NEAR(impacts[k].arm_position, 0.0, 1e-5 * deg_to_rad(9.0));
    previous = impacts[k].t_s;
  }
}

TEST(WiperMapPlant, LosesAPuckThatFliesOverTheArms) {
  const WedgeModel model = test::wiper_wedge(40.0, 0.7);
  WiperMapPlantConfig config;
  config.model = model;
  config.start = {0.0, Edge::kRight, 0.0, 8.0, 1.0};  // a throw far too strong for 1.2 m arms
  WiperMapPlant plant(config);
  std::vector<TrueImpact> impacts;
  EXPECT_EQ(plant.advance(1e-3, ArmCommand{}, impacts), PlantStatus::kLost);
  EXPECT_NE(plant.lost_reason().find("over the end"), std::string::npos) << plant.lost_reason();
}

}  // namespace
}  // namespace wiper::analytic

namespace wiper::analytic {
namespace {

// An inelastic ball on a paddle at rest stops bouncing and rests on it; a
// paddle that then falls away faster than g leaves it behind, in flight.
TEST(BallPlant, ARestingBallRidesThePaddleUntilItFallsAwayFasterThanG) {
  BallPlantConfig config;
  config.model.restitution = 0.0;
  config.ball_height_m = 0.1;
  BallPlant plant(config);
  std::vector<TrueImpact> impacts;
  for (int k = 0; k < 500; ++k) plant.advance(plant.time_s() + kTick, ArmCommand{}, impacts);
  EXPECT_EQ(impacts.size(), 1u);
  EXPECT_TRUE(plant.ball_resting());
  ArmCommand lift;
  lift.arms[0] = {0.0, 0.0, 5.0};  // pushing up: the ball rides along
  plant.advance(plant.time_s() + kTick, lift, impacts);
  EXPECT_TRUE(plant.ball_resting());
  EXPECT_NEAR(plant.flight_origin().s_m, 0.5 * 5.0 * kTick * kTick, 1e-15);
  ArmCommand drop;
  const ArmSample now = plant.measure_arms().arms[0];
  drop.arms[0] = {now.position, now.velocity, -2.0 * config.model.g_mps2};
  plant.advance(plant.time_s() + kTick, drop, impacts);
  EXPECT_FALSE(plant.ball_resting());
  EXPECT_GT(plant.flight_origin().s_m - 0.0, 0.0);
}

}  // namespace
}  // namespace wiper::analytic

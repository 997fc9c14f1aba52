#include "analytic/ball_map.h"

#include <gtest/gtest.h>

#include <cmath>

#include "analytic/ball_exact.h"
#include "analytic/ball_orbits.h"
#include "analytic/motion.h"
#include "core/units.h"

namespace wiper::analytic {
namespace {

// The map ignores the paddle's displacement: the flight lasts 2 v / g even when
// the paddle has moved in the meantime (here it is 3 cm lower, and the exact
// model lands later), and
// only sdot(t[k+1]) enters the impact rule.
TEST(BallMap, KeepsThePaddleStillDuringTheFlight) {
  BallModel model;
  model.restitution = 0.75;
  const double g = model.g_mps2, e = model.restitution, w = 2.0 * kPi;
  const SinusoidalMotion paddle(0.05, w);
  const BallState start{0.0, 0.0, 3.0};  // leaves the paddle at s = 0
  const BallStep step = step_ball_map(model, paddle, start);
  ASSERT_EQ(step.event, BallEvent::kImpact);
  const double t1 = 2.0 * 3.0 / g;
  EXPECT_DOUBLE_EQ(step.next.t_s, t1);
  EXPECT_DOUBLE_EQ(step.v_before_mps, -3.0);
  EXPECT_NEAR(step.next.v_mps, e * 3.0 + (1.0 + e) * 0.05 * w * std::cos(w * t1), 1e-14);
  const BallStep exact = step_ball_exact(model, paddle, start);
  ASSERT_EQ(exact.event, BallEvent::kImpact);
  EXPECT_GT(std::abs(exact.next.t_s - t1), 1e-3);  // the approximation is visible
}

// On a paddle at rest the approximation is exact: map and exact model agree.
TEST(BallMap, AgreesWithTheExactModelOnAPaddleAtRest) {
  BallModel model;
  const FixedMotion rest(0.0);
  const BallRun map = run_ball_map(model, rest, {0.1, 0.0, 4.0}, 8);
  const BallRun exact = run_ball_exact(model, rest, {0.1, 0.0, 4.0}, 8);
  ASSERT_TRUE(map.completed(8));
  ASSERT_TRUE(exact.completed(8));
  for (int k = 0; k < 8; ++k) {
    EXPECT_NEAR(map.steps[k].next.t_s, exact.steps[k].next.t_s, 1e-12) << k;
    EXPECT_NEAR(map.steps[k].next.v_mps, exact.steps[k].next.v_mps, 1e-12) << k;
  }
}

TEST(BallMap, StopsWhenTheBallCannotFly) {
  BallModel model;
  model.restitution = 0.0;
  const FixedMotion rest(0.0);
  const BallRun run = run_ball_map(model, rest, {0.0, 0.0, 1.0}, 4);
  ASSERT_EQ(run.steps.size(), 2u);
  EXPECT_EQ(run.steps[1].event, BallEvent::kSticking);
}

// Holmes' fixed point is a fixed point of the map too (same v*, same phase).
TEST(BallMap, HolmesOrbitIsAFixedPoint) {
  const double w = 2.0 * kPi * 1.1;
  for (const double e : {0.3, 0.5, 0.8}) {
    for (const int n : {1, 2}) {
      BallModel model;
      model.restitution = e;
      const double gamma = 0.5 * (existence_gamma(model, n) + map_stability_limit_gamma(model, n));
      const double amplitude = ball_amplitude_m(model, gamma, w);
      const BallOrbit orbit = period_n_orbit(model, amplitude, w, n);
      const SinusoidalMotion paddle(amplitude, w);
      const BallStep step = step_ball_map(model, paddle, orbit.fixed_point);
      ASSERT_EQ(step.event, BallEvent::kImpact);
      const double phase = w * (step.next.t_s - orbit.flight_time_s);
      EXPECT_LT(std::abs(step.next.v_mps / orbit.velocity_mps - 1.0), 1e-10) << e << " " << n;
      EXPECT_LT(std::abs(phase / orbit.phase_rad - 1.0), 1e-10) << e << " " << n;
    }
  }
}

// At the fixed point, in the coordinates of (4.1), the map linearises to
// [[e + 2b, b], [2, 1]] with b = -(1+e) Gamma sin(phi*) (derived by hand from
// t' = t + 2v/g, v' = e v + (1+e) sdot(t')): determinant e, not the exact
// model's e^2.
TEST(BallMap, JacobianHasDeterminantE) {
  const double w = 2.0 * kPi;
  for (const double e : {0.3, 0.5, 0.7, 0.9}) {
    BallModel model;
    model.restitution = e;
    const double gamma =
        0.6 * existence_gamma(model, 1) + 0.4 * map_stability_limit_gamma(model, 1);
    const double amplitude = ball_amplitude_m(model, gamma, w);
    const BallOrbit orbit = period_n_orbit(model, amplitude, w, 1);
    const Eigen::Matrix2d jacobian = finite_difference_jacobian(
        model, amplitude, w, 1, BallDynamics::kSmallAmplitudeMap);
    EXPECT_NEAR(jacobian.determinant(), e, 1e-7) << "e = " << e;
    const double b = (1.0 + e) * orbit.impact_acceleration_mps2 / model.g_mps2;
    Eigen::Matrix2d by_hand;
    by_hand << e + 2.0 * b, b, 2.0, 1.0;
    EXPECT_LT((jacobian - by_hand).cwiseAbs().maxCoeff(), 1e-7) << "e = " << e;
  }
}

// The map's period doubling sits at the "+1" form sqrt((n pi (1-e)/(1+e))^2 + 1),
// not at (3.17): for n = 1, e = 0.5 that is 1.448, against 1.527.
TEST(BallMap, PeriodDoublingEdgeIsThePlusOneForm) {
  const double w = 2.0 * kPi;
  for (const double e : {0.3, 0.5, 0.7}) {
    for (const int n : {1, 2}) {
      BallModel model;
      model.restitution = e;
      const double edge =
          numeric_period_doubling_gamma(model, n, BallDynamics::kSmallAmplitudeMap, w);
      EXPECT_NEAR(edge / map_stability_limit_gamma(model, n), 1.0, 1e-6) << e << " " << n;
      EXPECT_GT(std::abs(edge / exact_stability_limit_gamma(model, n) - 1.0), 1e-3);
    }
  }
  BallModel model;
  model.restitution = 0.5;
  EXPECT_NEAR(numeric_period_doubling_gamma(model, 1, BallDynamics::kSmallAmplitudeMap, w), 1.448,
              5e-4);
}

}  // namespace
}  // namespace wiper::analytic

#include "analytic/ball_exact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "analytic/motion.h"
#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::analytic {
namespace {

// s(t) = s0 + c t + a t^2 / 2: closed-form flights for a paddle moving at
// constant velocity (a = 0) or accelerating uniformly.
class QuadraticMotion final : public Motion {
 public:
  QuadraticMotion(double s0, double c, double a) : s0_(s0), c_(c), a_(a) {}
  MotionSample at(double t) const override {
    return {s0_ + c_ * t + 0.5 * a_ * t * t, c_ + a_ * t, a_};
  }
  double sampling_step_s() const override { return std::numeric_limits<double>::infinity(); }

 private:
  double s0_, c_, a_;
};

// A paddle at rest: the flight time is 2 v / g, and after k impacts
// v[k] = e^k v[0] and t[k] = t[0] + 2 v[0] / g (1 + e + ... + e^(k-1)).
TEST(BallExact, MatchesTheClosedFormOnAPaddleAtRest) {
  BallModel model;
  model.restitution = 0.6;
  const double g = model.g_mps2, e = model.restitution;
  const FixedMotion rest(0.2);
  const BallState start{0.3, 0.2, 3.0};
  const BallRun run = run_ball_exact(model, rest, start, 10);
  ASSERT_TRUE(run.completed(10));
  double t = start.t_s, v = start.v_mps;
  for (const BallStep& step : run.steps) {
    EXPECT_NEAR(step.v_before_mps, -v, 1e-12);
    t += 2.0 * v / g;
    v *= e;
    EXPECT_NEAR(step.next.t_s, t, 1e-12);  // the root to ~1e-12 s
    EXPECT_NEAR(step.next.v_mps, v, 1e-12);
    EXPECT_EQ(step.next.s_m, 0.2);
  }
}

// A paddle at constant velocity c and a ball thrown from h0 above it: the gap
// h0 + (v0 - c) tau - g tau^2 / 2 vanishes at the quadratic's positive root (3.6).
TEST(BallExact, MatchesTheQuadraticOnAPaddleAtConstantVelocity) {
  BallModel model;
  model.restitution = 0.8;
  const double g = model.g_mps2, e = model.restitution;
  for (const double c : {-0.7, 0.0, 0.4}) {
    const QuadraticMotion paddle(0.1, c, 0.0);
    const double t0 = 0.25, h0 = 0.35, v0 = 2.5;
    const BallState start{t0, paddle.at(t0).position + h0, v0};
    const BallStep step = step_ball_exact(model, paddle, start);
    ASSERT_EQ(step.event, BallEvent::kImpact) << "c = " << c;
    const double u = v0 - c;
    const double tau = (u + std::sqrt(u * u + 2.0 * g * h0)) / g;
    EXPECT_NEAR(step.next.t_s, t0 + tau, 1e-12) << "c = " << c;
    const double v_minus = v0 - g * tau;
    EXPECT_NEAR(step.v_before_mps, v_minus, 1e-11);
    EXPECT_NEAR(step.next.v_mps, (1.0 + e) * c - e * v_minus, 1e-11);  // (3.5)
    EXPECT_NEAR(step.next.s_m, paddle.at(t0 + tau).position, 1e-12);
    // From the paddle the next flight lasts 2 (v - c) / g.
    const BallStep again = step_ball_exact(model, paddle, step.next);
    ASSERT_EQ(again.event, BallEvent::kImpact);
    EXPECT_NEAR(again.next.t_s - step.next.t_s, 2.0 * (step.next.v_mps - c) / g, 1e-12);
  }
}

// A ball thrown above a sinusoidal paddle, against a brute-force scan of the gap
// sign at 1e-5 s and plain bisection: independent of first_crossing and Brent.
TEST(BallExact, FindsTheFirstCrossingOnASinusoidalPaddle) {
  BallModel model;
  const SinusoidalMotion paddle(0.1, 2.0 * kPi * 1.3);
  const BallState start{0.0, 0.3, 6.0};
  const auto gap = [&](double t) {
    const double tau = t - start.t_s;
    return start.s_m + start.v_mps * tau - 0.5 * model.g_mps2 * tau * tau -
           paddle.at(t).position;
  };
  double a = start.t_s, b = a;
  while (gap(b) > 0.0) {
    a = b;
    b += 1e-5;
  }
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (a + b);
    (gap(m) > 0.0 ? a : b) = m;
  }
  const BallStep step = step_ball_exact(model, paddle, start);
  ASSERT_EQ(step.event, BallEvent::kImpact);
  EXPECT_NEAR(step.next.t_s, 0.5 * (a + b), 1e-12);
  EXPECT_NEAR(step.next.s_m, paddle.at(step.next.t_s).position, 1e-15);
}

// A parabola tangent to the paddle's crest (Gamma = 3, so the crest decelerates
// at 3 g > g and the ball stays above it on both sides): kGrazing at the crest,
// not the later crossing. Lowered by 1 um it impacts before the crest; raised
// by 1 um it passes and lands well after.
TEST(BallExact, ReportsAGrazeAndSeparatesItFromNearbyImpacts) {
  BallModel model;
  const double w = 2.0 * kPi, g = model.g_mps2, amplitude = 3.0 * g / (w * w);
  const SinusoidalMotion paddle(amplitude, w);
  const double t_touch = 0.25;  // omega t = pi / 2: s = A, sdot = 0
  const double t0 = t_touch - 1.0 / w;
  const double tau = t0 - t_touch;
  const BallState tangent{t0, amplitude - 0.5 * g * tau * tau, -g * tau};
  const BallStep graze = step_ball_exact(model, paddle, tangent);
  ASSERT_EQ(graze.event, BallEvent::kGrazing);
  EXPECT_NEAR(graze.next.t_s, t_touch, 1e-7);
  EXPECT_NEAR(graze.next.v_mps, 0.0, 1e-6);

  BallState lower = tangent, higher = tangent;
  lower.s_m -= 1e-6;
  higher.s_m += 1e-6;
  const BallStep hit = step_ball_exact(model, paddle, lower);
  ASSERT_EQ(hit.event, BallEvent::kImpact);
  EXPECT_LT(hit.next.t_s, t_touch);
  EXPECT_GT(hit.next.t_s, t_touch - 1e-3);
  const BallStep pass = step_ball_exact(model, paddle, higher);
  ASSERT_EQ(pass.event, BallEvent::kImpact);
  EXPECT_GT(pass.next.t_s, t_touch + 2.0 / w);  // 3 (1 - cos x) = x^2 / 2 near x = 3.45
}

// A ball resting on the paddle (v = sdot) cannot leave it while the paddle
// accelerates upward or less than g downward: kSticking, state unchanged.
// Above g downward it separates, as it must.
TEST(BallExact, ReportsStickingOnlyWhenTheBallCannotLeave) {
  BallModel model;
  const double g = model.g_mps2, w = 2.0 * kPi;
  const FixedMotion rest(0.0);
  const BallStep at_rest = step_ball_exact(model, rest, {0.0, 0.0, 0.0});
  EXPECT_EQ(at_rest.event, BallEvent::kSticking);
  EXPECT_EQ(at_rest.next.t_s, 0.0);

  const SinusoidalMotion paddle(3.0 * g / (w * w), w);
  const double trough = 0.75;  // omega t = 3 pi / 2: accelerating upward at 3 g
  const MotionSample low = paddle.at(trough);
  EXPECT_EQ(step_ball_exact(model, paddle, {trough, low.position, low.velocity}).event,
            BallEvent::kSticking);
  const QuadraticMotion slower_than_g(0.0, 1.0, -0.5 * g);
  EXPECT_EQ(step_ball_exact(model, slower_than_g, {0.0, 0.0, 1.0}).event, BallEvent::kSticking);

  const double crest = 0.25;  // decelerating at 3 g: the ball is left behind
  const MotionSample high = paddle.at(crest);
  const BallStep leaves = step_ball_exact(model, paddle, {crest, high.position, high.velocity});
  EXPECT_EQ(leaves.event, BallEvent::kImpact);
  EXPECT_GT(leaves.next.t_s, crest);
}

// A paddle falling away faster than gravity: the ball never lands, and the
// search ends at its horizon.
TEST(BallExact, EndsWithNoImpactWhenThePaddleOutrunsTheBall) {
  BallModel model;
  const QuadraticMotion falling(0.0, 0.0, -2.0 * model.g_mps2);
  BallSearchOptions options;
  options.horizon_s = 3.0;
  const BallStep step = step_ball_exact(model, falling, {0.0, 0.0, 0.0}, options);
  EXPECT_EQ(step.event, BallEvent::kNoImpact);
  EXPECT_NEAR(step.next.t_s, 3.0, 1e-12);
  EXPECT_NEAR(step.next.v_mps, -3.0 * model.g_mps2, 1e-12);
}

// e = 0 on a paddle at rest: one impact kills the velocity, the next step sticks,
// and the run stops there.
TEST(BallExact, RunStopsAtTheFirstNonImpact) {
  BallModel model;
  model.restitution = 0.0;
  const FixedMotion rest(0.0);
  const BallRun run = run_ball_exact(model, rest, {0.0, 0.0, 2.0}, 5);
  ASSERT_EQ(run.steps.size(), 2u);
  EXPECT_EQ(run.steps[0].event, BallEvent::kImpact);
  EXPECT_NEAR(run.steps[0].next.t_s, 4.0 / model.g_mps2, 1e-12);
  EXPECT_EQ(run.steps[1].event, BallEvent::kSticking);
  EXPECT_FALSE(run.completed(5));
}

TEST(BallModel, RefusesUnphysicalParameters) {
  BallModel model;
  model.restitution = 1.2;
  try {
    model.validate();
    FAIL() << "e = 1.2 accepted";
  } catch (const ParameterError& error) {
    EXPECT_EQ(error.name(), "e");
  }
  model.restitution = 0.5;
  model.g_mps2 = 0.0;
  EXPECT_THROW(model.validate(), ParameterError);
  const FixedMotion rest;
  EXPECT_THROW(step_ball_exact(model, rest, {0.0, 0.0, 1.0}), ParameterError);
}

}  // namespace
}  // namespace wiper::analytic

// The blind ball controllers' internal model, piece by piece (ball_observer.h).
#include "controllers/ball_observer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"

namespace wiper::controllers {
namespace {

constexpr double kG = 9.81;

// (4.14) is a copy of the flight (3.4) and the impact rule (3.5): on any
// ballistic flight between two measured impacts it returns the true v[k].
TEST(BallObserver, VelocityObserverIsExactOnABallisticFlight) {
  for (const double e : {0.0, 0.5, 0.7, 0.95}) {
    const BallImpact previous{0.3, 0.1, 0.5};
    const double v0 = 5.0, s1 = -0.05, sdot1 = 0.8;  // the ball leaves at v0, lands on s1
    const double tau = (v0 + std::sqrt(v0 * v0 - 2 * kG * (s1 - previous.s_m))) / kG;  // (3.6)
    const BallImpact current{previous.t_s + tau, s1, sdot1};
    const double v_before = v0 - kG * tau;
    const double v_true = -e * v_before + (1 + e) * sdot1;  // (3.5)
    EXPECT_NEAR(observe_velocity(previous, current, e, kG), v_true, 1e-12) << e;
    EXPECT_TRUE(consistent_flight(previous, current, kG, 0.01));
  }
}

// A pair of impacts no flight links: the ball would have left slower than the
// arm, or arrived moving up faster than it; or the flight is too short.
TEST(BallObserver, ConsistentFlightRefusesImpossiblePairs) {
  const BallImpact previous{1.0, 0.0, 0.0};
  EXPECT_FALSE(consistent_flight(previous, {1.001, 0.0, 0.0}, kG, 0.05));  // too short
  // Arrival 0.5 s later 3 m higher: the ball would have had to leave at 8.45 m/s
  // and still rise at 3.5 m/s on arrival, faster than an arm at rest.
  EXPECT_FALSE(consistent_flight(previous, {1.5, 3.0, 0.0}, kG, 0.05));
  // Leaving: an arm moving up at 8 m/s cannot be left behind by a 4.9 m/s ball.
  EXPECT_FALSE(consistent_flight({1.0, 0.0, 8.0}, {2.0, 0.0, 0.0}, kG, 0.05));
  EXPECT_TRUE(consistent_flight(previous, {2.0, 0.0, 0.0}, kG, 0.05));
  EXPECT_FALSE(consistent_flight(previous, {NAN, 0.0, 0.0}, kG, 0.05));
}

// (4.19)'s zero sits at z0 = -(e^2 + gamma/g (1+e)^2): gamma_stat puts it at
// +1 (theory notes, misprint 3: zero static gain), gamma_dyn at 0 (no dynamics);
// gamma_stat is the middle of (3.19)'s range and (4.23) orders them.
TEST(BallObserver, GammaSymbolsPlaceTheZeroOf419) {
  for (double e = 0.05; e < 1.0; e += 0.05) {
    const auto zero = [&](double gamma) { return -(e * e + gamma / kG * (1 + e) * (1 + e)); };
    EXPECT_NEAR(zero(gamma_stat(e, kG)), 1.0, 1e-12) << e;
    EXPECT_NEAR(zero(gamma_dyn(e, kG)), 0.0, 1e-12) << e;
    EXPECT_NEAR(2 * gamma_stat(e, kG), -2 * (1 + e * e) / ((1 + e) * (1 + e)) * kG, 1e-12);
    EXPECT_LT(gamma_stat(e, kG), gamma_dyn(e, kG));
    EXPECT_LE(gamma_dyn(e, kG), 0.0);
  }
}

// The trace reads an impact instant back from the tick after it: exact for an
// arm that follows each tick's quadratic, across a jump of the command.
TEST(BallObserver, ArmTraceReadsTheArmBackAtAnImpactInstant) {
  ArmTrace trace;
  const double tick = 1e-3;
  Quadratic arm{0.0, 0.2, -1.0, 3.0};
  double acceleration_before = 0;
  for (int j = 0; j <= 100; ++j) {
    const double t = j * tick;
    const ArmSetpoint now = arm.at(t);
    trace.record(t, {now.position, now.velocity}, acceleration_before);
    if (j == 50) arm = {t, -0.4, 2.0, -5.0};  // the command jumps at a tick
    acceleration_before = arm.acceleration;
  }
  for (const double t : {0.0123456, 0.0499999, 0.0504, 0.0876543}) {
    ArmSample sample;
    ASSERT_TRUE(trace.at(t, sample));
    const Quadratic& expected = t <= 0.05 ? Quadratic{0.0, 0.2, -1.0, 3.0} : arm;
    EXPECT_NEAR(sample.position, expected.at(t).position, 1e-12) << t;
    EXPECT_NEAR(sample.velocity, expected.at(t).velocity, 1e-12) << t;
  }
  ArmSample sample;
  EXPECT_FALSE(trace.at(0.2, sample));   // in the future
  EXPECT_FALSE(trace.at(-0.1, sample));  // before the trace
}

// The fallback sinusoid is on Holmes's period-one orbit of flight T: at its
// impact phase the arm is at the centre with the rate (1-e)/(1+e) v* that
// sustains v* = g T / 2 (3.5), decelerating at gamma_stat; Gamma inside (3.17).
TEST(BallObserver, HolmesSinusoidIsOnThePeriodOneOrbit) {
  const double e = 0.7, flight = 1.3, center = 0.05, t0 = 2.0;
  const HolmesSinusoid s = HolmesSinusoid::period_one(e, kG, flight, center, t0);
  const double v_star = kG * flight / 2, t_impact = t0 + (s.phase_rad + kPi / 2) / s.omega_radps;
  const ArmSetpoint at_impact = s.at(t_impact);
  EXPECT_NEAR(at_impact.position, center, 1e-12);
  EXPECT_NEAR(at_impact.velocity, (1 - e) / (1 + e) * v_star, 1e-12);
  EXPECT_NEAR(at_impact.acceleration, gamma_stat(e, kG), 1e-12);
  EXPECT_NEAR(s.at(t_impact + flight).position, center, 1e-12);  // one impact per period
  const double gamma = s.amplitude_m * s.omega_radps * s.omega_radps / kG;
  const double c = kPi * (1 - e) / (1 + e), d = 2 * (1 + e * e) / ((1 + e) * (1 + e));
  EXPECT_GT(gamma, c);
  EXPECT_LT(gamma, std::sqrt(c * c + d * d));
  EXPECT_NEAR(s.at(t0).velocity, 0.0, 1e-12);  // starts at its trough
  EXPECT_LT(s.at(t0).position, center);
}

// (4.24): nu uniform in [-1, 1], reproducible from its seed.
TEST(BallObserver, ObserverNoiseIsUniformAndSeeded) {
  ObserverNoise a, b;
  a.reset(0.2, 42);
  b.reset(0.2, 42);
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double f = a.factor();
    EXPECT_EQ(f, b.factor());
    ASSERT_GE(f, 0.8);
    ASSERT_LE(f, 1.2);
    sum += f - 1;
    sum2 += (f - 1) * (f - 1);
  }
  EXPECT_NEAR(sum / n, 0.0, 0.005);
  EXPECT_NEAR(sum2 / n, 0.04 / 3, 0.001);  // the variance of eps nu: eps^2 / 3
  a.reset(0.0, 1);
  EXPECT_EQ(a.factor(), 1.0);
}

// Reference times cycle through the flight pattern; a lagging axis sits a
// fraction of the next flight later (7.1).
TEST(BallObserver, ReferenceClockFollowsTheFlightPattern) {
  ReferenceClock clock(ReferenceSchedule({{1, 0.0, 0.0, {0.9, 1.1}}, {5, 0.0, 0.0, {1.0}}}));
  clock.anchor(10.0, 0.0);
  // T(2) = 1.1, T(3) = 0.9, T(4) = 1.1 (counted from the segment's start), then 1.0.
  EXPECT_NEAR(clock.time(1, 0.0), 10.0, 1e-12);
  EXPECT_NEAR(clock.time(2, 0.0), 11.1, 1e-12);
  EXPECT_NEAR(clock.time(4, 0.0), 13.1, 1e-12);
  EXPECT_NEAR(clock.time(6, 0.0), 15.1, 1e-12);
  EXPECT_NEAR(clock.time(2, 0.25), 11.1 + 0.25 * 0.9, 1e-12);
  EXPECT_EQ(clock.nearest_slot(12.3, 0.0, 1), 3);
  EXPECT_EQ(clock.nearest_slot(12.3, 0.0, 4), 4);
  ReferenceClock lagging(ReferenceSchedule({{1, 0.0, 0.0, {2.0}}}));
  lagging.anchor(5.0, 0.4);  // the lagging axis's first impact anchors the leader's clock
  EXPECT_NEAR(lagging.time(1, 0.0), 4.2, 1e-12);
  EXPECT_NEAR(lagging.time(1, 0.4), 5.0, 1e-12);
}

}  // namespace
}  // namespace wiper::controllers

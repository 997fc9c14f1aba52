// Hand-made sensor faults fed to the blind laws: a missed impact, a false one
// (far from the prediction, and just before the true one), a late one, and
// garbage. No command may be non-finite or leave the arm's range (the harness
// asserts it at every tick).
#include <gtest/gtest.h>

#include "ball_harness.h"

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "controllers/ball_controller.h"
#include "controllers/registry.h"
#include "core/units.h"

namespace wiper::controllers {
namespace {

using test::Harness;
using test::ball_constants;
using test::ball_spec;
using test::fallback_impacts;
using test::kG;
using test::kTick;

const BallAxisStatus& status(const Harness& h) {
  return dynamic_cast<const BallController&>(*h.controller).status();
}

ControllerSpec deadbeat() {
  return ball_spec("deadbeat", {{"gamma_mps2", "gamma_dyn"}}, {{1, 0.0, kG / 2, {}}});
}

// Tracking from two impacts on the fallback's orbit: the second impact's time
// and the predicted t_u.
std::pair<double, double> start_tracking(Harness& h) {
  const auto [t1, t2] = fallback_impacts(0.7, 1.0);
  h.impact(t1);
  h.impact(t2);
  h.run_until(t2 + 0.01);
  EXPECT_TRUE(status(h).tracking);
  return {t2, status(h).predicted_impact_s};
}

double observer(const Harness& h, double t_previous, double t) {  // (4.14), e = 0.7
  const ArmSample a = h.arm_at(t_previous), b = h.arm_at(t);
  const double e = 0.7, dt = t - t_previous;
  return e * kG / 2 * dt - e * (b.position - a.position) / dt + (1 + e) * b.velocity;
}

// A missed detection: assumed to have happened at t_u once the window is past;
// three in a row are a fault, and the fallback runs until two consistent
// impacts are seen again.
TEST(BallFaultsHandFed, MissedImpactsAreAssumedThenFallBackAndRecover) {
  Harness h(deadbeat(), PlantKind::kBall, ball_constants());
  const auto [t2, t_u] = start_tracking(h);
  const double window = 0.4 * (t_u - t2);
  h.run_until(t_u + window - 0.002);
  EXPECT_EQ(status(h).virtual_impacts, 0);
  h.run_until(t_u + window + 0.002);
  EXPECT_EQ(status(h).virtual_impacts, 1);
  EXPECT_EQ(status(h).impact_number, 3);
  EXPECT_TRUE(status(h).tracking);
  h.run_until(t_u + 3.0);
  EXPECT_EQ(status(h).virtual_impacts, 3);
  EXPECT_EQ(status(h).faults, 1);
  EXPECT_FALSE(status(h).tracking);
  const double t = h.now();
  h.impact(t + 0.5);
  h.impact(t + 1.5);
  h.run_until(t + 1.6);
  EXPECT_TRUE(status(h).tracking);
}

// A false detection far from the prediction is rejected and changes nothing.
TEST(BallFaultsHandFed, FalseImpactFarFromThePredictionChangesNothing) {
  Harness clean(deadbeat(), PlantKind::kBall, ball_constants());
  Harness faulty(deadbeat(), PlantKind::kBall, ball_constants());
  const double t_u = start_tracking(clean).second;
  start_tracking(faulty);
  faulty.impact(t_u - 0.6);
  clean.run_until(t_u - 0.1);
  faulty.run_until(t_u - 0.1);
  EXPECT_EQ(status(faulty).rejected, 1);
  EXPECT_EQ(clean.last().arms[0].position, faulty.last().arms[0].position);
  EXPECT_EQ(status(faulty).predicted_impact_s, t_u);
}

// A false detection just before the true one is accepted first, then
// superseded by the true one, nearer the prediction: the observer (4.14) runs
// again from the impact before, not from the false one.
TEST(BallFaultsHandFed, FalseImpactJustBeforeTheTrueOneIsSuperseded) {
  Harness h(deadbeat(), PlantKind::kBall, ball_constants());
  const auto [t2, t_u] = start_tracking(h);
  const double t_false = t_u - 0.15, t3 = t_u + 0.004;  // the true impact, 4 ms late
  h.impact(t_false);
  h.run_until(t_false + 0.01);
  EXPECT_NEAR(status(h).velocity_estimate, observer(h, t2, t_false), 1e-9);  // taken at first
  h.impact(t3);
  h.run_until(t3 + 0.3);
  EXPECT_EQ(status(h).superseded, 1);
  EXPECT_EQ(status(h).impact_number, 3);
  EXPECT_NEAR(status(h).velocity_estimate, observer(h, t2, t3), 1e-9);
  EXPECT_GT(std::abs(observer(h, t_false, t3) - observer(h, t2, t3)), 1.0);
}

// A late detection inside the window is used as the impact: the observer
// (4.14) then sees the late time.
TEST(BallFaultsHandFed, LateImpactInsideTheWindowIsUsed) {
  Harness h(deadbeat(), PlantKind::kBall, ball_constants());
  const auto [t2, t_u] = start_tracking(h);
  const double late = t_u + 0.05;
  h.impact(late);
  h.run_until(late + 0.01);
  EXPECT_EQ(status(h).impact_number, 3);
  EXPECT_EQ(status(h).rejected, 0);
  EXPECT_NEAR(status(h).velocity_estimate, observer(h, t2, late), 1e-9);
}

// Garbage from a broken sensor: NaN and infinite times, times before the run
// or in the future, duplicates, unknown arms. Every controller of this group
// keeps commanding finite positions inside the range.
TEST(BallFaultsHandFed, GarbageEventsNeverBreakTheCommand) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  PlantConstants wedge = ball_constants();
  wedge.kind = PlantKind::kSquareWedge;
  wedge.arm_count = 2;
  wedge.g_mps2 = 2.539;
  const std::vector<std::pair<ControllerSpec, PlantConstants>> cases = {
      {deadbeat(), ball_constants()},
      {ball_spec("deadbeat_integral", {{"gamma_mps2", "gamma_stat"}}, {{1, 0.0, 0.0, {1.0}}}), ball_constants()},
      {ball_spec("blind_mirror", {{"noise_level", "0.2"}}, {{1, 0.0, kG / 2, {}}}), ball_constants()},
      {ball_spec("square_wedge_phase", {}, {{1, 0.0, 0.0, {2.0}}}), wedge}};
  for (const auto& [spec, constants] : cases) {
    Harness h(spec, constants.kind, constants);
    for (const double t : {nan, inf, -inf, -1.0, 0.5, 0.5, 0.5000001, 1e9, 1.7, 2.7, 2.7})
      for (int arm = -1; arm <= 2; ++arm) h.impact(t, arm);
    h.run_until(12.0);  // the harness asserts every command
    SUCCEED() << spec.name;
  }
}

}  // namespace
}  // namespace wiper::controllers

// Chapter 7's conclusion on the rotational map: the closed loop (7.8) holds the
// period-one pattern on either branch of the impact acceleration when the
// impact times are exact, but only the decelerating branch survives noisy
// impact times (docs/reproductions.md, sweeps/wiper_impact_acceleration.yaml);
// on the physics plant, whose impacts the map only approximates, the
// accelerating branch loses the puck as soon as the loop closes.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "runner/scenario_run.h"
#include "scenario/loader.h"

namespace wiper::runner {
namespace {

ScenarioRun run_period_one(int sign, double jitter_s, int seed) {
  scenario::LoadOptions options;
  options.overrides = {"reference.preset=~", "reference.half_period_s=~",
                       "reference.segments=[{from_impact: 1, flight_times_s: [0.9090909090909091]}]",
                       "initial.orbit.perturbation=0.05", "stop.impacts=1000",
                       "controller.parameters.impact_acceleration_sign=" + std::to_string(sign),
                       "sensor.jitter_s=" + std::to_string(jitter_s), "seed=" + std::to_string(seed)};
  return run_scenario(scenario::load_scenario(WIPER_SCENARIO_DIR "/wiper_chapter7_closed_loop.yaml", options));
}

// Fig. 7.1's physics setting (4 kg arms, 20 N m, e believed 0.663, the
// realised value), tracking the period-one pattern, exact impact times.
ScenarioRun run_on_physics(int sign) {
  scenario::LoadOptions options;
  options.overrides = {"plant.backend=physics", "plant.arm_mass_kg=4", "motors.torque_limit_nm=20",
                       "controller.restitution_estimate=0.663", "reference.preset=~", "reference.half_period_s=~",
                       "reference.segments=[{from_impact: 1, flight_times_s: [0.9090909090909091]}]",
                       "stop.impacts=300", "controller.parameters.impact_acceleration_sign=" + std::to_string(sign)};
  return run_scenario(scenario::load_scenario(WIPER_SCENARIO_DIR "/wiper_chapter7_closed_loop.yaml", options));
}

double spread(const ScenarioRun& run) { return run.steady.flight_std_s; }

TEST(ImpactAcceleration, BothBranchesHoldThePatternWithExactImpactTimes) {
  for (int sign : {-1, 1}) {
    const ScenarioRun run = run_period_one(sign, 0.0, 1);
    std::printf("[measured] sign %+d, no jitter: %s, flight %.9f s (pi/omega 0.909090909)\n", sign,
                run.verdict.c_str(), run.steady.flight_mean_s);
    EXPECT_EQ(run.verdict, "stabilised");
    EXPECT_NEAR(run.steady.flight_mean_s, 0.9090909090909091, 1e-6);
  }
}

TEST(ImpactAcceleration, TheAcceleratingBranchAmplifiesJitterAndLosesThePuck) {
  // 1 ms of jitter: both hold, the accelerating branch with a far wider spread.
  const ScenarioRun decelerating = run_period_one(-1, 0.001, 1), accelerating = run_period_one(1, 0.001, 1);
  std::printf("[measured] 1 ms jitter: flight spread %.2e s decelerating, %.2e s accelerating\n",
              spread(decelerating), spread(accelerating));
  ASSERT_EQ(decelerating.result.outcome, closed_loop::RunOutcome::kCompleted);
  ASSERT_EQ(accelerating.result.outcome, closed_loop::RunOutcome::kCompleted);
  EXPECT_GT(spread(accelerating), 5.0 * spread(decelerating));
  // 5 ms: the decelerating branch keeps every seed's puck for 1000 impacts, the
  // accelerating one loses every one.
  for (int seed : {1, 2, 3}) {
    const ScenarioRun kept = run_period_one(-1, 0.005, seed), lost = run_period_one(1, 0.005, seed);
    std::printf("[measured] 5 ms jitter, seed %d: decelerating %zu impacts (%s), accelerating %zu (%s)\n", seed,
                kept.result.true_impacts.size(), kept.verdict.c_str(), lost.result.true_impacts.size(),
                lost.verdict.c_str());
    EXPECT_EQ(kept.result.outcome, closed_loop::RunOutcome::kCompleted);
    EXPECT_EQ(kept.result.true_impacts.size(), 1000u);
    EXPECT_EQ(lost.result.outcome, closed_loop::RunOutcome::kLost);
  }
}

TEST(ImpactAcceleration, OnThePhysicsTheAcceleratingBranchIsLostWhenTheLoopCloses) {
  const ScenarioRun decelerating = run_on_physics(-1), accelerating = run_on_physics(1);
  std::printf("[measured] physics: decelerating %s after %zu impacts (flight %.5f s); accelerating %s after %zu: %s\n",
              decelerating.verdict.c_str(), decelerating.result.true_impacts.size(), decelerating.steady.flight_mean_s,
              accelerating.verdict.c_str(), accelerating.result.true_impacts.size(),
              accelerating.result.reason.c_str());
  EXPECT_EQ(decelerating.verdict, "stabilised");
  EXPECT_NEAR(decelerating.steady.flight_mean_s, 0.9090909090909091, 1e-3);
  ASSERT_EQ(accelerating.result.outcome, closed_loop::RunOutcome::kLost);
  // The loop closes at impact 10 (open_loop_impacts); the puck does not survive it long.
  EXPECT_LE(accelerating.result.true_impacts.size(), 20u);
}

}  // namespace
}  // namespace wiper::runner

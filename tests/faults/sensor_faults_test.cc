// Missed, false and late impact detections at rates from 1 % to 10 %, on the
// rotational map with the two controllers of the survival figure
// (docs/reliability.md): Chapter 7's wiper_feedback, which acts on every
// measured impact, and the sensorless sinusoid, which ignores them. Every run
// must end completed or lost with a reason, never as a controller fault; the
// sensor must drop about the fraction it is asked to; and the sinusoid, which
// never reads an impact, must juggle exactly as with an ideal sensor.
#include <cmath>
#include <gtest/gtest.h>
#include <string>

#include "fault_harness.h"

namespace wiper::faults {
namespace {

// Chapter 7's experiment, period-one reference (pi/omega = 0.909 s).
const char* const kFeedback = R"(
plant: {kind: wiper, backend: map, theta_deg: 40, incline_deg: 15, restitution: 0.7}
controller:
  name: wiper_feedback
  parameters: {kappa_fb: 0.4, amplitude_deg: 9, omega_radps: 3.4557519189487724}
reference:
  segments: [{from_impact: 1, flight_times_s: [0.9090909090909091]}]
initial: {orbit: {n: 1, m: 1, perturbation: 0}}
stop: {impacts: 200}
)";

// Chapter 6's open-loop period-one orbit (scenarios/wiper_period_one_open_loop.yaml).
const char* const kSinusoidal = R"(
plant: {kind: wiper, backend: map, theta_deg: 40, incline_deg: 15, restitution: 0.5}
controller:
  name: sinusoidal
  parameters: {amplitude_deg: 12, omega_radps: 4.0734, m: 1}
initial: {orbit: {n: 1, m: 1, perturbation: 0.02}}
stop: {impacts: 200}
)";

std::string with_sensor(const char* base, const std::string& sensor, int seed) {
  return std::string(base).append("sensor: {").append(sensor).append("}\nseed: ").append(std::to_string(seed)).append("\n");
}

std::string sensor_for(const std::string& kind, double rate) {
  const std::string r = std::to_string(rate);
  if (kind == "missed") return "miss_probability: " + r;
  // A false detection per impact at `rate`: the flights last about 0.8-0.9 s.
  if (kind == "false") return "false_rate_hz: " + std::to_string(rate / 0.85);
  return "late_probability: " + r + ", late_delay_s: 0.05";
}

void expect_clear_status(const closed_loop::ClosedLoopResult& result) {
  EXPECT_NE(result.outcome, closed_loop::RunOutcome::kControllerFault) << result.reason;
  if (result.outcome == closed_loop::RunOutcome::kLost) {
    EXPECT_FALSE(result.reason.empty());
  } else if (result.outcome == closed_loop::RunOutcome::kCompleted) {
    EXPECT_EQ(result.true_impacts.size(), 200u);
  }
  EXPECT_TRUE(std::isfinite(result.end_time_s));
}

TEST(SensorFaults, EveryRateOfEveryFaultEndsWithAClearStatus) {
  for (const char* base : {kFeedback, kSinusoidal})
    for (const std::string kind : {"missed", "false", "late"})
      for (const double rate : {0.01, 0.02, 0.05, 0.10})
        for (int seed = 1; seed <= 2; ++seed) {
          SCOPED_TRACE(kind + " at " + std::to_string(rate) + ", seed " + std::to_string(seed) +
                       (base == kFeedback ? ", wiper_feedback" : ", sinusoidal"));
          expect_clear_status(run_loop(scenario_from(with_sensor(base, sensor_for(kind, rate), seed))));
        }
}

// Each true impact is missed with probability p, independently: over many
// impacts the measured fraction lies within 5 binomial standard deviations.
TEST(SensorFaults, TheSensorMissesTheFractionItIsAskedTo) {
  for (const double p : {0.01, 0.05, 0.10}) {
    const auto result = run_loop(scenario_from(with_sensor(kSinusoidal, sensor_for("missed", p), 3)));
    ASSERT_EQ(result.outcome, closed_loop::RunOutcome::kCompleted) << result.reason;
    const double n = static_cast<double>(result.true_impacts.size());
    const double missed = n - static_cast<double>(result.measured_impacts.size());
    EXPECT_NEAR(missed / n, p, 5 * std::sqrt(p * (1 - p) / n)) << p;
  }
}

TEST(SensorFaults, TheSensorlessSinusoidIgnoresEveryDetectionFault) {
  const auto ideal = run_loop(scenario_from(kSinusoidal));
  ASSERT_EQ(ideal.outcome, closed_loop::RunOutcome::kCompleted) << ideal.reason;
  const auto faulty = run_loop(scenario_from(with_sensor(
      kSinusoidal, "miss_probability: 0.1, false_rate_hz: 0.1, late_probability: 0.1, latency_s: 0.01", 5)));
  ASSERT_EQ(faulty.true_impacts.size(), ideal.true_impacts.size());
  for (size_t i = 0; i < ideal.true_impacts.size(); ++i)
    EXPECT_EQ(faulty.true_impacts[i].t_s, ideal.true_impacts[i].t_s) << i;
  EXPECT_NE(faulty.measured_impacts.size(), ideal.measured_impacts.size());  // the faults did happen
}

}  // namespace
}  // namespace wiper::faults

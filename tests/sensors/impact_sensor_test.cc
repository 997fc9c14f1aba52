#include "sensors/impact_sensor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/parameter_error.h"

namespace wiper::sensors {
namespace {

// Feeds one true impact per `period` for `count` impacts, alternating arms,
// and collects what the sensor reports by the end.
std::vector<ImpactEvent> observe_train(ImpactSensor& sensor, int count, double period) {
  std::vector<ImpactEvent> events;
  for (int k = 1; k <= count; ++k) {
    TrueImpact impact;
    impact.t_s = k * period;
    impact.arm = k % 2;
    sensor.collect(impact.t_s, events);
    sensor.observe(impact);
  }
  sensor.collect(count * period + 10.0, events);
  return events;
}

TEST(ImpactSensor, IdealReportsEveryImpactAtItsInstant) {
  ImpactSensor sensor({}, 2);
  const auto events = observe_train(sensor, 100, 0.9);
  ASSERT_EQ(events.size(), 100u);
  for (int k = 1; k <= 100; ++k) {
    EXPECT_EQ(events[k - 1].t_s, k * 0.9);
    EXPECT_EQ(events[k - 1].arm, k % 2);
  }
}

TEST(ImpactSensor, DelaysWithinLatencyAndJitter) {
  ImpactSensorModel model;
  model.latency_s = 2e-3;
  model.jitter_s = 1e-3;
  ImpactSensor sensor(model, 2);
  const auto events = observe_train(sensor, 1000, 1.0);
  ASSERT_EQ(events.size(), 1000u);
  double smallest = 1, largest = 0;
  for (int k = 1; k <= 1000; ++k) {
    const double delay = events[k - 1].t_s - k * 1.0;
    smallest = std::min(smallest, delay);
    largest = std::max(largest, delay);
  }
  EXPECT_GE(smallest, 2e-3 - 1e-12);
  EXPECT_LE(largest, 3e-3 + 1e-12);
  EXPECT_GT(largest - smallest, 0.9e-3);  // the jitter is used
}

// Misses and spurious detections at their configured rates, within 4 sigma.
TEST(ImpactSensor, MissesAndInventsImpactsAtTheConfiguredRates) {
  ImpactSensorModel model;
  model.miss_probability = 0.2;
  model.false_rate_hz = 0.5;
  model.seed = 7;
  ImpactSensor sensor(model, 2);
  const int count = 10000;
  const auto events = observe_train(sensor, count, 1.0);
  int true_reported = 0, spurious = 0;
  for (const ImpactEvent& event : events) {
    const double nearest = std::round(event.t_s);
    (std::abs(event.t_s - nearest) < 1e-12 && nearest >= 1 && nearest <= count ? true_reported : spurious)++;
  }
  const double expected_missed = 0.2 * count, sigma_missed = std::sqrt(count * 0.2 * 0.8);
  EXPECT_NEAR(count - true_reported, expected_missed, 4 * sigma_missed);
  const double expected_false = 0.5 * (count + 10.0);
  EXPECT_NEAR(spurious, expected_false, 4 * std::sqrt(expected_false));
}

TEST(ImpactSensor, SameSeedSameEventsOtherSeedOthers) {
  ImpactSensorModel model;
  model.miss_probability = 0.1;
  model.false_rate_hz = 0.2;
  model.jitter_s = 1e-3;
  ImpactSensor a(model, 2), b(model, 2);
  const auto first = observe_train(a, 500, 0.9), second = observe_train(b, 500, 0.9);
  ASSERT_EQ(first.size(), second.size());
  for (size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].t_s, second[i].t_s);
    EXPECT_EQ(first[i].arm, second[i].arm);
  }
  model.seed = 2;
  ImpactSensor c(model, 2);
  const auto third = observe_train(c, 500, 0.9);
  bool differs = third.size() != first.size();
  for (size_t i = 0; !differs && i < first.size(); ++i) differs = third[i].t_s != first[i].t_s;
  EXPECT_TRUE(differs);
}

TEST(ImpactSensor, RefusesImpossibleRates) {
  ImpactSensorModel model;
  model.miss_probability = 1.5;
  EXPECT_THROW(ImpactSensor(model, 2), ParameterError);
  model.miss_probability = 0;
  model.latency_s = -1e-3;
  EXPECT_THROW(ImpactSensor(model, 2), ParameterError);
}

}  // namespace
}  // namespace wiper::sensors

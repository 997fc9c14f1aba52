// Both impact sensors behind sensors/sensor.h: the loop's order (observe after
// each advance, collect at each tick) and what each detection reports.
// ImpactSensor hears the true impacts themselves; AccelerometerSensor hears a
// synthetic arm through an ArmMotionFeed (a rate jump where an impact is) and
// is shown the true impacts only to name the one each crossing reports.
#include "sensors/sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "sensors/accelerometer_sensor.h"
#include "sensors/impact_sensor.h"

namespace wiper::sensors {
namespace {

constexpr double kStep = 1e-3;

// One arm at rest but for a rate jump of `jump` rad/s at each impact's step;
// the drive acceleration is 0 (the motor does nothing), so the residual is
// the jump over the step.
class SyntheticFeed final : public ArmMotionFeed {
 public:
  double jump = 0.01, noise_free_rate = 0;
  std::vector<double> impacts;  // true impact times
  double t_s = 0;
  void advance_to(double t_end_s) { t_end_ = t_end_s; }
  void take(std::vector<ArmMotionSample>& samples) override {
    for (; t_s + kStep <= t_end_ + 1e-12; t_s += kStep) {
      ArmMotionSample sample;
      sample.t_s = t_s + kStep;
      double rate = 0;
      for (double ti : impacts)
        if (ti <= sample.t_s - 1e-12) rate -= jump;  // seen at the end of the step holding it
      sample.rate_radps = {rate, 0.0};
      sample.drive_acceleration_radps2 = {0.0, 0.0};
      samples.push_back(sample);
    }
  }

 private:
  double t_end_ = 0;
};

TrueImpact impact_at(double t_s, int arm) {
  TrueImpact impact;
  impact.t_s = t_s;
  impact.arm = arm;
  return impact;
}

// Drives a sensor as run_closed_loop does, with the impacts of `feed` (if any) or `truth`.
std::vector<Detection> drive(Sensor& sensor, const std::vector<TrueImpact>& truth, SyntheticFeed* feed,
                             double duration_s) {
  std::vector<Detection> detections;
  std::size_t next = 0;
  for (long tick = 0; static_cast<double>(tick) * kStep < duration_s; ++tick) {
    const double t = static_cast<double>(tick) * kStep, t_next = t + kStep;
    sensor.collect(t, detections);
    std::vector<TrueImpact> fresh;
    while (next < truth.size() && truth[next].t_s <= t_next) fresh.push_back(truth[next++]);
    if (feed) feed->advance_to(t_next);
    sensor.observe(t_next, fresh);
  }
  sensor.collect(duration_s + 1.0, detections);
  return detections;
}

TEST(Sensor, ContactDetectionsNameTheImpactTheyReport) {
  ImpactSensorModel model;
  model.latency_s = 0.002;
  model.miss_probability = 0.3;
  model.false_rate_hz = 2.0;
  model.seed = 5;
  ImpactSensor sensor(model, 2);
  std::vector<TrueImpact> truth;
  for (int k = 0; k < 40; ++k) truth.push_back(impact_at(0.5 + 0.45 * k + 0.0003, k % 2));
  const std::vector<Detection> detections = drive(sensor, truth, nullptr, 20.0);
  int reported = 0, spurious = 0;
  for (const Detection& d : detections) {
    if (d.true_impact < 0) {
      ++spurious;
      continue;
    }
    ++reported;
    const TrueImpact& i = truth[static_cast<std::size_t>(d.true_impact)];
    EXPECT_NEAR(d.event.t_s, i.t_s + 0.002, 1e-12);
    EXPECT_EQ(d.event.arm, i.arm);
  }
  EXPECT_GT(spurious, 10);              // 2 Hz over 20 s
  EXPECT_GT(reported, 15);              // 30 % missed of 40
  EXPECT_LT(reported, 40);
}

TEST(Sensor, AccelerometerHearsTheFeedAndNamesEachImpact) {
  SyntheticFeed feed;
  std::vector<TrueImpact> truth;
  for (int k = 0; k < 10; ++k) {
    const double t = 0.2 + 0.3 * k + 0.0004;
    truth.push_back(impact_at(t, 0));
    feed.impacts.push_back(t);
  }
  AccelerometerSensorModel model;
  model.threshold_radps2 = 5.0;  // the jump is 10 rad/s^2 over one step
  AccelerometerSensor sensor(model, 2, &feed);
  const std::vector<Detection> detections = drive(sensor, truth, &feed, 4.0);
  ASSERT_EQ(detections.size(), truth.size());
  for (std::size_t k = 0; k < detections.size(); ++k) {
    EXPECT_EQ(detections[k].true_impact, static_cast<int>(k));
    EXPECT_EQ(detections[k].event.arm, 0);
    // At the end of the step that holds the impact.
    EXPECT_NEAR(detections[k].event.t_s, std::ceil(truth[k].t_s / kStep) * kStep, 1e-9);
  }
}

TEST(Sensor, AccelerometerCrossingsWithoutAnImpactAreSpurious) {
  SyntheticFeed feed;
  feed.impacts = {0.5, 1.5};  // the arm is kicked...
  AccelerometerSensorModel model;
  model.threshold_radps2 = 5.0;
  AccelerometerSensor sensor(model, 2, &feed);
  // ...but only the first kick is a true impact.
  const std::vector<Detection> detections = drive(sensor, {impact_at(0.5, 0)}, &feed, 2.0);
  ASSERT_EQ(detections.size(), 2u);
  EXPECT_EQ(detections[0].true_impact, 0);
  EXPECT_EQ(detections[1].true_impact, -1);
}

TEST(Sensor, AccelerometerNoiseAboveTheThresholdIsHeardBelowItIsNot) {
  for (const double noise : {4.0, 40.0}) {
    SyntheticFeed feed;  // no impact at all
    AccelerometerSensorModel model;
    model.threshold_radps2 = 5.0;
    model.noise_radps2 = noise;
    model.refractory_s = 0.0;
    AccelerometerSensor sensor(model, 2, &feed);
    const std::vector<Detection> detections = drive(sensor, {}, &feed, 2.0);
    if (noise < model.threshold_radps2) {
      EXPECT_TRUE(detections.empty());
    } else {
      // |u| >= 5/40 for a uniform u in [-1, 1]: 7/8 of about 2 x 2000 samples.
      EXPECT_GT(detections.size(), 3000u);
    }
  }
}

TEST(Sensor, AccelerometerNoiseDoesNotChangeTheDetectionsDraws) {
  // The noise has its own stream: with a noise far below the kick, every
  // detection keeps its jittered time.
  std::vector<double> times[2];
  for (int run = 0; run < 2; ++run) {
    SyntheticFeed feed;
    std::vector<TrueImpact> truth;
    for (int k = 0; k < 10; ++k) {
      truth.push_back(impact_at(0.2 + 0.3 * k, 0));
      feed.impacts.push_back(0.2 + 0.3 * k);
    }
    AccelerometerSensorModel model;
    model.threshold_radps2 = 5.0;
    model.jitter_s = 0.004;
    model.noise_radps2 = run == 0 ? 0.0 : 0.5;
    AccelerometerSensor sensor(model, 2, &feed);
    for (const Detection& d : drive(sensor, truth, &feed, 4.0)) times[run].push_back(d.event.t_s);
  }
  EXPECT_EQ(times[0], times[1]);
}

}  // namespace
}  // namespace wiper::sensors

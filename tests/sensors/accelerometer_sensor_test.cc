// The accelerometer-like impact sensor on synthetic arm rates: a 9 deg,
// 1.1 pi rad/s sinusoid (the servo's own motion) with one-step rate jumps where
// impacts would be. The plant-side checks (true impacts on the full Bullet
// plant) are in tests/physics/accelerometer_plant_test.cc.
#include "sensors/accelerometer_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/parameter_error.h"

namespace wiper::sensors {
namespace {

constexpr double kStep = 1e-3, kAmplitude = 9.0 * std::numbers::pi / 180, kOmega = 1.1 * std::numbers::pi;

// The sinusoid's rate, plus a rate drop of `jump` from each impact on: a puck
// pushing the arm out by (1 + e) m v r / I, which the servo then removes over
// `recovery_s` (a linear return: a constant recovery acceleration).
struct SyntheticArm {
  double jump = 0.3, recovery_s = 0.03;
  double rate(double t, const std::vector<double>& impacts) const {
    double w = kAmplitude * kOmega * std::cos(kOmega * t);
    for (double ti : impacts)
      if (t >= ti) w -= jump * std::max(0.0, 1.0 - (t - ti) / recovery_s);
    return w;
  }
};

// Impacts at 0.5 + k * period (alternating arms), sampled every step for `duration_s`.
std::vector<ImpactEvent> run(AccelerometerSensor& sensor, double duration_s, double period,
                             std::vector<double>* impact_samples = nullptr) {
  std::vector<double> impacts[2];
  for (int k = 0; 0.5 + k * period < duration_s; ++k) {
    // Each impact lands inside a step; its first sample is the step's end.
    const double ti = std::ceil((0.5 + k * period) / kStep) * kStep;
    impacts[k % 2].push_back(ti);
    if (impact_samples) impact_samples->push_back(ti);
  }
  const SyntheticArm arm;
  std::vector<ImpactEvent> events;
  for (long n = 0; static_cast<double>(n) * kStep <= duration_s; ++n) {
    const double t = static_cast<double>(n) * kStep;
    for (int i = 0; i < 2; ++i) sensor.sample_rate(t, i, arm.rate(t + 1e-12, impacts[i]));
    sensor.collect(t, events);
  }
  sensor.collect(duration_s + 1.0, events);
  return events;
}

TEST(AccelerometerSensor, SinusoidAloneNeverFires) {
  AccelerometerSensor sensor({}, 2);
  const SyntheticArm arm;
  std::vector<ImpactEvent> events;
  for (long n = 0; n <= 20000; ++n) {  // 20 s
    const double t = static_cast<double>(n) * kStep;
    for (int i = 0; i < 2; ++i) sensor.sample_rate(t, i, (i == 0 ? 1 : -1) * arm.rate(t, {}));
    sensor.collect(t, events);
  }
  EXPECT_TRUE(events.empty());
  // The sinusoid's acceleration A omega^2 = 1.9 rad/s^2 is removed by the
  // high-pass down to about tau A omega^3 = 0.2 rad/s^2.
  EXPECT_LT(sensor.peak_high_pass(0), 0.5);
  EXPECT_LT(sensor.peak_high_pass(1), 0.5);
}

TEST(AccelerometerSensor, OneDetectionPerImpactAtItsSample) {
  AccelerometerSensor sensor({}, 2);
  std::vector<double> samples;
  const auto events = run(sensor, 20.0, 0.45, &samples);
  ASSERT_EQ(events.size(), samples.size());  // the servo's recovery never fires again
  for (std::size_t k = 0; k < samples.size(); ++k) {
    EXPECT_NEAR(events[k].t_s, samples[k], 1e-9);
    EXPECT_EQ(events[k].arm, static_cast<int>(k % 2));
  }
}

TEST(AccelerometerSensor, RefractoryPeriodAbsorbsAFastRecovery) {
  // A recovery in 3 ms accelerates at 100 rad/s^2, above the threshold.
  AccelerometerSensorModel model;
  AccelerometerSensor sensor(model, 1);
  std::vector<ImpactEvent> events;
  for (long n = 0; n < 2000; ++n) {
    const double t = static_cast<double>(n) * kStep, since = t - 0.5;
    const double w = since < 0 ? 0.0 : -0.3 * std::max(0.0, 1.0 - since / 0.003);
    sensor.sample_rate(t, 0, w);
    sensor.collect(t, events);
  }
  EXPECT_EQ(events.size(), 1u);
  EXPECT_GE(sensor.peak_high_pass(0), 250.0);  // the jump itself: 0.3 rad/s in 1 ms
}

TEST(AccelerometerSensor, LatencyAndJitterBoundTheDelay) {
  AccelerometerSensorModel model;
  model.latency_s = 2e-3;
  model.jitter_s = 1e-3;
  AccelerometerSensor sensor(model, 2);
  std::vector<double> samples;
  const auto events = run(sensor, 400.0, 0.45, &samples);
  ASSERT_EQ(events.size(), samples.size());
  double mean = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const double delay = events[k].t_s - samples[k];
    EXPECT_GE(delay, 2e-3 - 1e-12);
    EXPECT_LE(delay, 3e-3 + 1e-12);
    mean += delay / static_cast<double>(samples.size());
  }
  EXPECT_NEAR(mean, 2.5e-3, 0.05e-3);  // uniform jitter: 888 draws, sd 0.01 ms
}

TEST(AccelerometerSensor, MissAndFalseRatesFollowTheModel) {
  AccelerometerSensorModel model;
  model.miss_probability = 0.2;
  model.false_rate_hz = 0.5;
  model.seed = 11;
  AccelerometerSensor sensor(model, 2);
  std::vector<double> samples;
  const auto events = run(sensor, 2000.0, 0.9, &samples);
  int matched = 0, spurious = 0;
  std::size_t j = 0;
  for (const ImpactEvent& e : events) {
    while (j < samples.size() && samples[j] < e.t_s - 1e-9) ++j;
    if (j < samples.size() && std::abs(samples[j] - e.t_s) < 1e-9) ++matched;
    else ++spurious;
  }
  EXPECT_EQ(sensor.crossings(), static_cast<int>(samples.size()));  // every impact crosses
  // 2222 impacts: reported 0.8 of them, sd 0.0085; 1000 false expected, sd 32.
  EXPECT_NEAR(static_cast<double>(matched) / static_cast<double>(samples.size()), 0.8, 0.03);
  EXPECT_NEAR(spurious, 1000, 110);
}

TEST(AccelerometerSensor, SameSeedSameDetections) {
  AccelerometerSensorModel model;
  model.miss_probability = 0.3;
  model.false_rate_hz = 1.0;
  model.jitter_s = 2e-3;
  AccelerometerSensor a(model, 2), b(model, 2);
  model.seed = 2;
  AccelerometerSensor c(model, 2);
  const auto ea = run(a, 100.0, 0.45), eb = run(b, 100.0, 0.45), ec = run(c, 100.0, 0.45);
  ASSERT_EQ(ea.size(), eb.size());
  for (std::size_t k = 0; k < ea.size(); ++k) EXPECT_EQ(ea[k].t_s, eb[k].t_s);
  bool differs = ea.size() != ec.size();
  for (std::size_t k = 0; !differs && k < ea.size(); ++k) differs = ea[k].t_s != ec[k].t_s;
  EXPECT_TRUE(differs);
}

TEST(AccelerometerSensor, ThresholdIsHalfTheSlowestKick) {
  // 50 g puck, e = 0.7, 0.05 m/s at 0.3 m on an arm of 0.48 kg m^2 about its
  // pivot: M = 5.33 kg there, impulse 1.7 * 0.0495 * 0.05 N s, rate jump
  // 0.3 * 0.00421 / 0.48 = 0.00263 rad/s, over 1 ms and halved: 1.316 rad/s^2.
  SmallestImpact smallest;
  const double m = 0.05, arm_mass = 0.48 / 0.09;
  const double jump = 0.3 * 1.7 * m * arm_mass / (m + arm_mass) * 0.05 / 0.48;
  EXPECT_NEAR(impact_threshold_radps2(smallest), 0.5 * jump / 1e-3, 1e-12);
  EXPECT_NEAR(impact_threshold_radps2(smallest), 1.316, 1e-3);
  smallest.speed_mps = 0;
  EXPECT_THROW(impact_threshold_radps2(smallest), ParameterError);
}

TEST(AccelerometerSensor, DriveResidualHearsOnlyTheKick) {
  // The arm's rate follows its drive exactly (any motion: the sinusoid plus a
  // servo correction accelerating at 10 rad/s^2 for 50 ms every second), except
  // for one-step kicks of the slowest impact's size every 0.45 s.
  AccelerometerSensorModel model;
  SmallestImpact smallest;
  model.threshold_radps2 = impact_threshold_radps2(smallest);
  const double kick = 2 * model.threshold_radps2 * kStep;  // the slowest impact's rate jump
  AccelerometerSensor sensor(model, 1);
  std::vector<ImpactEvent> events;
  double rate = 0, next_impact = 0.5;
  int impacts = 0;
  for (long n = 1; n <= 20000; ++n) {
    const double t = static_cast<double>(n) * kStep;
    const double servo = std::fmod(t, 1.0) < 0.05 ? 10.0 : 0.0;
    const double drive = -kAmplitude * kOmega * kOmega * std::sin(kOmega * t) + servo;
    rate += drive * kStep;
    if (t >= next_impact) {
      rate -= kick;
      next_impact += 0.45;
      ++impacts;
    }
    sensor.sample_rate(t, 0, rate, drive);
    sensor.collect(t, events);
  }
  EXPECT_EQ(static_cast<int>(events.size()), impacts);
  EXPECT_NEAR(sensor.peak_high_pass(0), 2 * model.threshold_radps2, 1e-6);
  // Without the drive, the high-pass hears the servo's 10 rad/s^2 steps.
  AccelerometerSensor blind(model, 1);
  rate = 0;
  events.clear();
  for (long n = 1; n <= 2000; ++n) {
    const double t = static_cast<double>(n) * kStep;
    rate += (std::fmod(t, 1.0) < 0.05 ? 10.0 : 0.0) * kStep;
    blind.sample_rate(t, 0, rate);
    blind.collect(t, events);
  }
  EXPECT_FALSE(events.empty());
}

TEST(AccelerometerSensor, RefusesImpossibleModels) {
  AccelerometerSensorModel model;
  model.threshold_radps2 = 0;
  EXPECT_THROW(AccelerometerSensor(model, 2), ParameterError);
  model = {};
  model.miss_probability = 1.5;
  EXPECT_THROW(AccelerometerSensor(model, 2), ParameterError);
  EXPECT_THROW(AccelerometerSensor({}, 3), ParameterError);
}

}  // namespace
}  // namespace wiper::sensors

#include "sensors/accelerometer_sensor.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/parameter_error.h"

namespace wiper::sensors {

void AccelerometerSensorModel::validate() const {
  const double inf = std::numeric_limits<double>::infinity();
  require_in_range("accelerometer.threshold_radps2", threshold_radps2, 0.0, inf, Bound::kOpen,
                   Bound::kOpen, "rad/s^2");
  require_in_range("accelerometer.high_pass_time_constant_s", high_pass_time_constant_s, 0.0, inf,
                   Bound::kOpen, Bound::kOpen, "s");
  require_in_range("accelerometer.refractory_s", refractory_s, 0.0, inf, Bound::kClosed, Bound::kOpen, "s");
  require_in_range("accelerometer.latency_s", latency_s, 0.0, inf, Bound::kClosed, Bound::kOpen, "s");
  require_in_range("accelerometer.jitter_s", jitter_s, 0.0, inf, Bound::kClosed, Bound::kOpen, "s");
  require_in_range("accelerometer.miss_probability", miss_probability, 0.0, 1.0, Bound::kClosed,
                   Bound::kClosed);
  require_in_range("accelerometer.false_rate_hz", false_rate_hz, 0.0, inf, Bound::kClosed,
                   Bound::kOpen, "Hz");
  require_in_range("accelerometer.noise_radps2", noise_radps2, 0.0, inf, Bound::kClosed, Bound::kOpen,
                   "rad/s^2");
}

double impact_threshold_radps2(const SmallestImpact& impact) {
  require_positive("smallest_impact.speed", impact.speed_mps, "m/s");
  require_positive("smallest_impact.distance", impact.distance_m, "m");
  require_positive("smallest_impact.puck_mass", impact.puck_mass_kg, "kg");
  require_positive("smallest_impact.arm_pivot_inertia", impact.arm_pivot_inertia_kgm2, "kg m^2");
  require_positive("smallest_impact.step", impact.step_s, "s");
  const double r = impact.distance_m, m = impact.puck_mass_kg;
  const double arm_mass_at_r = impact.arm_pivot_inertia_kgm2 / (r * r);
  const double impulse = (1 + impact.restitution) * m * arm_mass_at_r / (m + arm_mass_at_r) * impact.speed_mps;
  const double rate_jump = r * impulse / impact.arm_pivot_inertia_kgm2;
  return 0.5 * rate_jump / impact.step_s;
}

AccelerometerSensor::AccelerometerSensor(const AccelerometerSensorModel& model, int arm_count,
                                         ArmMotionFeed* feed)
    : model_(model), arm_count_(arm_count), feed_(feed), random_(model.seed),
      // Any fixed offset gives a stream independent of the detections' draws.
      noise_random_(model.seed ^ 0x9e3779b97f4a7c15ULL),
      false_detections_(model.false_rate_hz, arm_count, random_) {
  model_.validate();
  if (arm_count < 1 || arm_count > kMaxArms)
    throw ParameterError("accelerometer.arm_count", format_number(arm_count), "1 or 2");
}

bool AccelerometerSensor::take_rate(double t_s, int arm, double rate_radps, double& acceleration_radps2) {
  ArmFilter& f = arms_[static_cast<std::size_t>(arm)];
  const bool differentiable = f.has_rate && t_s > f.rate_t_s;
  if (differentiable) acceleration_radps2 = (rate_radps - f.rate) / (t_s - f.rate_t_s);
  f.has_rate = true;
  f.rate_t_s = t_s;
  f.rate = rate_radps;
  return differentiable;
}

void AccelerometerSensor::sample_rate(double t_s, int arm, double rate_radps) {
  double acceleration = 0;
  if (take_rate(t_s, arm, rate_radps, acceleration)) sample_acceleration(t_s, arm, acceleration);
}

void AccelerometerSensor::sample_rate(double t_s, int arm, double rate_radps,
                                      double drive_acceleration_radps2) {
  if (std::isnan(drive_acceleration_radps2)) return sample_rate(t_s, arm, rate_radps);
  double acceleration = 0;
  if (take_rate(t_s, arm, rate_radps, acceleration))
    test_residual(t_s, arm, acceleration + noise() - drive_acceleration_radps2);
}

double AccelerometerSensor::noise() {
  if (model_.noise_radps2 <= 0.0) return 0.0;
  return model_.noise_radps2 * (2.0 * noise_random_.uniform() - 1.0);
}

void AccelerometerSensor::sample_acceleration(double t_s, int arm, double measured_radps2) {
  ArmFilter& f = arms_[static_cast<std::size_t>(arm)];
  const double acceleration_radps2 = measured_radps2 + noise();
  if (!f.has_acceleration) {
    // Start the low-pass on the first value: a filter started at zero would
    // see the commanded acceleration as a step and fire at once.
    f.has_acceleration = true;
    f.low_pass = acceleration_radps2;
    f.acceleration_t_s = t_s;
    return;
  }
  // First-order high-pass y = a - low_pass(a): an impact is a one-step spike,
  // the sinusoid's acceleration changes by A omega^3 dt per step.
  const double high_pass = acceleration_radps2 - f.low_pass;
  const double dt = std::max(0.0, t_s - f.acceleration_t_s);
  f.low_pass += dt / (model_.high_pass_time_constant_s + dt) * high_pass;
  f.acceleration_t_s = t_s;
  test_residual(t_s, arm, high_pass);
}

void AccelerometerSensor::test_residual(double t_s, int arm, double residual_radps2) {
  ArmFilter& f = arms_[static_cast<std::size_t>(arm)];
  f.peak = std::max(f.peak, std::abs(residual_radps2));
  if (std::abs(residual_radps2) >= model_.threshold_radps2 && t_s >= f.refractory_until_s) {
    // The refractory period starts at every crossing, reported or missed: the
    // servo's recovery from a missed impact must not report it late.
    f.refractory_until_s = t_s + model_.refractory_s;
    ++crossings_;
    detect(t_s, arm);
  }
}

// The earliest unreported true impact on `arm` in the window before t_s,
// searched from the newest back (the truths are in time order).
int AccelerometerSensor::attribute(double t_s, int arm) {
  int found = -1;
  for (std::size_t i = truths_.size(); i-- > 0;) {
    const Truth& truth = truths_[i];
    const double after = t_s - truth.t_s;
    if (after > kAttributionWindow_s) break;
    if (!truth.reported && truth.arm == arm && after >= 0) found = static_cast<int>(i);
  }
  if (found >= 0) truths_[static_cast<std::size_t>(found)].reported = true;
  return found;
}

void AccelerometerSensor::detect(double t_s, int arm) {
  const int reports = attribute(t_s, arm);
  const double miss = random_.uniform(), jitter = random_.uniform();
  if (miss < model_.miss_probability) return;
  const double at = t_s + model_.latency_s + model_.jitter_s * jitter;
  queue_.push({{at, arm}, reports});
}

void AccelerometerSensor::observe(double, const std::vector<TrueImpact>& impacts) {
  for (const TrueImpact& impact : impacts) truths_.push_back({impact.t_s, impact.arm, false});
  if (!feed_) return;
  samples_.clear();
  feed_->take(samples_);
  for (const ArmMotionSample& sample : samples_)
    for (int i = 0; i < arm_count_; ++i) {
      const auto arm = static_cast<std::size_t>(i);
      sample_rate(sample.t_s, i, sample.rate_radps[arm], sample.drive_acceleration_radps2[arm]);
    }
}

void AccelerometerSensor::collect(double t_s, std::vector<Detection>& ready) {
  false_detections_.emit_until(t_s, random_, queue_);
  queue_.take_ready(t_s, ready);
}

}  // namespace wiper::sensors

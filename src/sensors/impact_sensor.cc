#include "sensors/impact_sensor.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/parameter_error.h"

namespace wiper::sensors {

void ImpactSensorModel::validate() const {
  const double inf = std::numeric_limits<double>::infinity();
  require_in_range("sensor.latency_s", latency_s, 0.0, inf, Bound::kClosed, Bound::kOpen, "s");
  require_in_range("sensor.jitter_s", jitter_s, 0.0, inf, Bound::kClosed, Bound::kOpen, "s");
  require_in_range("sensor.miss_probability", miss_probability, 0.0, 1.0, Bound::kClosed, Bound::kClosed);
  require_in_range("sensor.false_rate_hz", false_rate_hz, 0.0, inf, Bound::kClosed, Bound::kOpen, "Hz");
  require_in_range("sensor.late_probability", late_probability, 0.0, 1.0, Bound::kClosed, Bound::kClosed);
  require_in_range("sensor.late_delay_s", late_delay_s, 0.0, inf, Bound::kClosed, Bound::kOpen, "s");
}

ImpactSensor::ImpactSensor(const ImpactSensorModel& model, int arm_count)
    : model_(model), arm_count_(arm_count), random_(model.seed),
      next_false_s_(std::numeric_limits<double>::infinity()) {
  model_.validate();
  schedule_next_false(0.0);
}

double ImpactSensor::uniform() {
  // 53 random bits: the same double for the same seed on every platform
  // (std::uniform_real_distribution is not specified bit for bit).
  return static_cast<double>(random_() >> 11) * 0x1.0p-53;
}

void ImpactSensor::schedule_next_false(double after_s) {
  if (model_.false_rate_hz <= 0.0) return;
  // Exponential waiting time of a Poisson process; 1 - u avoids log(0).
  next_false_s_ = after_s - std::log(1.0 - uniform()) / model_.false_rate_hz;
}

void ImpactSensor::observe(const TrueImpact& impact) {
  const double miss = uniform(), jitter = uniform(), late = uniform();
  if (miss < model_.miss_probability) return;
  double delay = model_.latency_s + model_.jitter_s * jitter;
  if (late < model_.late_probability) delay += model_.late_delay_s;
  // The sensor time-stamps the detection, not the impact: a late detection
  // carries a late time, as an accelerometer's threshold crossing does.
  pending_.push_back({impact.t_s + delay, {impact.t_s + delay, impact.arm}});
}

void ImpactSensor::collect(double t_s, std::vector<ImpactEvent>& ready) {
  while (next_false_s_ <= t_s) {
    const int arm = std::min(arm_count_ - 1, static_cast<int>(uniform() * arm_count_));
    pending_.push_back({next_false_s_, {next_false_s_, arm}});
    schedule_next_false(next_false_s_);
  }
  std::stable_sort(pending_.begin(), pending_.end(),
                   [](const Pending& a, const Pending& b) { return a.available_s < b.available_s; });
  size_t taken = 0;
  while (taken < pending_.size() && pending_[taken].available_s <= t_s)
    ready.push_back(pending_[taken++].event);
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(taken));
}

}  // namespace wiper::sensors

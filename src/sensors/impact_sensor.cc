#include "sensors/impact_sensor.h"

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
    : model_(model), random_(model.seed),
      false_detections_(model.false_rate_hz, arm_count, random_) {
  model_.validate();
}

void ImpactSensor::observe(double, const std::vector<TrueImpact>& impacts) {
  for (const TrueImpact& impact : impacts) observe(impact);
}

void ImpactSensor::observe(const TrueImpact& impact) {
  const int index = observed_++;
  const double miss = random_.uniform(), jitter = random_.uniform(), late = random_.uniform();
  if (miss < model_.miss_probability) return;
  double delay = model_.latency_s + model_.jitter_s * jitter;
  if (late < model_.late_probability) delay += model_.late_delay_s;
  // The sensor time-stamps the detection, not the impact: a late detection
  // carries a late time, as an accelerometer's threshold crossing does.
  queue_.push({{impact.t_s + delay, impact.arm}, index});
}

void ImpactSensor::collect(double t_s, std::vector<Detection>& ready) {
  false_detections_.emit_until(t_s, random_, queue_);
  queue_.take_ready(t_s, ready);
}

}  // namespace wiper::sensors

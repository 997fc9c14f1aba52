#include "sensors/detections.h"

#include <algorithm>
#include <cmath>

namespace wiper::sensors {

FalseDetections::FalseDetections(double rate_hz, int arm_count, SensorRandom& random)
    : rate_hz_(rate_hz), arm_count_(arm_count) {
  schedule(0.0, random);
}

void FalseDetections::schedule(double after_s, SensorRandom& random) {
  if (rate_hz_ <= 0.0) return;
  // Exponential waiting time of a Poisson process; 1 - u avoids log(0).
  next_s_ = after_s - std::log(1.0 - random.uniform()) / rate_hz_;
}

void FalseDetections::emit_until(double t_s, SensorRandom& random, DetectionQueue& queue) {
  while (next_s_ <= t_s) {
    const int arm = std::min(arm_count_ - 1, static_cast<int>(random.uniform() * arm_count_));
    queue.push({{next_s_, arm}, -1});
    schedule(next_s_, random);
  }
}

void DetectionQueue::take_ready(double t_s, std::vector<Detection>& ready) {
  std::stable_sort(pending_.begin(), pending_.end(),
                   [](const Detection& a, const Detection& b) { return a.event.t_s < b.event.t_s; });
  size_t taken = 0;
  while (taken < pending_.size() && pending_[taken].event.t_s <= t_s) ready.push_back(pending_[taken++]);
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(taken));
}

void append_events(const std::vector<Detection>& detections, std::vector<ImpactEvent>& events) {
  for (const Detection& detection : detections) events.push_back(detection.event);
}

}  // namespace wiper::sensors

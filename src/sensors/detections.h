#pragma once
// What every sensor model shares: a seeded uniform draw in [0, 1) that is the
// same double for the same seed on every platform, the spurious detections of
// a Poisson process on a random arm, and the queue of detections waiting for
// their report time (sensor.h's Detection: the event and the true impact it
// reports).

#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "core/control_types.h"
#include "sensors/sensor.h"

namespace wiper::sensors {

class SensorRandom {
 public:
  explicit SensorRandom(std::uint64_t seed) : engine_(seed) {}
  // 53 random bits (std::uniform_real_distribution is not specified bit for bit).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 engine_;
};

// Detections ordered by the time they become available to a controller.
class DetectionQueue {
 public:
  void push(const Detection& detection) { pending_.push_back(detection); }
  // Moves the detections available by t_s to `ready`, in time order.
  void take_ready(double t_s, std::vector<Detection>& ready);

 private:
  std::vector<Detection> pending_;  // each stamped with its report time
};

// The events alone, for callers that keep no record of the truth.
void append_events(const std::vector<Detection>& detections, std::vector<ImpactEvent>& events);

class FalseDetections {
 public:
  // Draws the first detection's time at once (so the draws' order is fixed).
  FalseDetections(double rate_hz, int arm_count, SensorRandom& random);
  // Queues the spurious detections up to t_s.
  void emit_until(double t_s, SensorRandom& random, DetectionQueue& queue);

 private:
  double rate_hz_;
  int arm_count_;
  double next_s_ = std::numeric_limits<double>::infinity();
  void schedule(double after_s, SensorRandom& random);
};

}  // namespace wiper::sensors

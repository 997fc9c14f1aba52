#pragma once
// The contact-event impact sensor (sensor.h's first implementation): it hears
// each true impact the plant reports. The ideal sensor reports every impact at
// its true instant; a faulty one, like the real accelerometers, reports late
// (latency, jitter, occasional late detections), misses some impacts and
// reports spurious ones. Every random draw comes from the model's seed, so a
// run is reproducible.

#include <cstdint>
#include <vector>

#include "core/control_types.h"
#include "plant/plant.h"
#include "sensors/detections.h"
#include "sensors/sensor.h"

namespace wiper::sensors {

struct ImpactSensorModel {
  double latency_s = 0;           // every detection is this late
  double jitter_s = 0;            // plus a uniform draw in [0, jitter]
  double miss_probability = 0;    // a true impact goes unreported
  double false_rate_hz = 0;       // spurious detections (Poisson), on a random arm
  double late_probability = 0;    // a detection comes late_delay_s later than usual
  double late_delay_s = 0.05;
  std::uint64_t seed = 1;
  void validate() const;          // probabilities in [0, 1], times >= 0 (ParameterError)
  bool operator==(const ImpactSensorModel&) const = default;
};

class ImpactSensor final : public Sensor {
 public:
  ImpactSensor(const ImpactSensorModel& model, int arm_count);
  // Each true impact, in turn, as observe(impact).
  void observe(double t_s, const std::vector<TrueImpact>& impacts) override;
  void collect(double t_s, std::vector<Detection>& ready) override;
  // A true impact happened: schedule its detection (or drop it).
  void observe(const TrueImpact& impact);
  // Moves to time t_s: appends, in time order, the events of the detections
  // available by then (their report time <= t_s), spurious ones included.
  using Sensor::collect;

 private:
  ImpactSensorModel model_;
  int observed_ = 0;  // true impacts so far
  SensorRandom random_;
  FalseDetections false_detections_;
  DetectionQueue queue_;
};

}  // namespace wiper::sensors

#pragma once
// The impact sensor's interface: the only path from the plant to the impact
// times a controller receives. The closed loop (closed_loop/closed_loop.h) tells the
// sensor, after each advance of the plant, what happened (the true impacts of
// that advance); the sensor decides what it detects and when, and hands its
// detections over once their report time has come. Two implementations:
//   - ImpactSensor (impact_sensor.h): the contact-event sensor, which hears
//     each true impact and reports it late, jittered, or not at all, plus
//     spurious detections;
//   - AccelerometerSensor (accelerometer_sensor.h): the lab's accelerometers
//     (thesis Section 7.3.1), which hear the arms' own motion through an
//     ArmMotionFeed and never see the true impacts' times.
//
// Each detection carries, for the record only (impacts.csv, summary.json),
// the true impact it reports: the controller gets the ImpactEvent alone.

#include <array>
#include <vector>

#include "core/control_types.h"
#include "plant/plant.h"

namespace wiper::sensors {

struct Detection {
  ImpactEvent event;     // what the controller receives: report time and arm
  int true_impact = -1;  // index of the true impact it reports (0-based, in the
                         // order the loop observed them), -1 for a spurious one
};

// One physics step of the arms, as an accelerometer on them hears it.
struct ArmMotionSample {
  double t_s = 0;
  std::array<double, kMaxArms> rate_radps{};
  // What the arm's motor and weight alone gave it over the step (NaN: unknown).
  std::array<double, kMaxArms> drive_acceleration_radps2{};
};

// Where an accelerometer's samples come from (the runner adapts the physics
// plant's step tap to it): the samples since the previous call, in time order.
class ArmMotionFeed {
 public:
  virtual ~ArmMotionFeed() = default;
  virtual void take(std::vector<ArmMotionSample>& samples) = 0;
};

class Sensor {
 public:
  virtual ~Sensor() = default;
  // The plant has advanced to t_s; `impacts` are the true impacts of that
  // advance, in time order (every true impact of the run passes here once).
  virtual void observe(double t_s, const std::vector<TrueImpact>& impacts) = 0;
  // Appends, in time order, the detections available by t_s (report time
  // <= t_s), spurious ones included.
  virtual void collect(double t_s, std::vector<Detection>& ready) = 0;
  // The same, the controller's events alone (for callers that keep no record
  // of which true impact each reports).
  void collect(double t_s, std::vector<ImpactEvent>& ready);
};

}  // namespace wiper::sensors

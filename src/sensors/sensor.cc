#include "sensors/sensor.h"

#include "sensors/detections.h"

namespace wiper::sensors {

void Sensor::collect(double t_s, std::vector<ImpactEvent>& ready) {
  std::vector<Detection> detections;
  collect(t_s, detections);
  append_events(detections, ready);
}

}  // namespace wiper::sensors

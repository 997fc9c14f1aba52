#pragma once
// The closed loop: plant, impact sensor and controller, stepped at the control
// period. At each tick the controller first receives the measured impacts that
// the sensor has made available, then the arms' measurement, and returns the
// command that the plant holds until the next tick. The plant's true impacts go
// to the sensor and to the record, never to the controller.

#include <string>
#include <vector>

#include "controllers/controller.h"
#include "plant/plant.h"
#include "sensors/impact_sensor.h"  // the contact-event sensor most callers pass
#include "sensors/sensor.h"

namespace wiper::closed_loop {

struct ClosedLoopOptions {
  double tick_s = 1e-3;       // control period
  double duration_s = 60.0;   // stop after this much simulated time...
  int max_impacts = 1000;     // ...or this many true impacts
};

enum class RunOutcome {
  kCompleted,        // reached the duration or the impact count
  kLost,             // the plant lost the object (reason from the plant)
  kControllerFault,  // the controller threw, or returned a non-finite command
  kPlantFault,       // the plant threw: a model or solver failure, not a lost object
  kSensorFault,      // the impact sensor threw
};
// Any of the three faults: the run stopped because a part failed, not because
// of the physics.
bool is_fault(RunOutcome outcome);
const char* to_string(RunOutcome outcome);

struct ClosedLoopResult {
  RunOutcome outcome = RunOutcome::kCompleted;
  std::string reason;
  std::vector<TrueImpact> true_impacts;
  std::vector<ImpactEvent> measured_impacts;  // as delivered to the controller
  // For the record: per measured impact, the index in true_impacts of the
  // impact it reports, -1 for a spurious detection (sensors/sensor.h).
  std::vector<int> measured_reports;
  int clamped_commands = 0;  // ticks where a command left the arms' range and was clamped
  double end_time_s = 0;
};

// Runs until the options' limits or a fault; the controller is reset with
// `controller_constants` (the estimates it is allowed to know). An exception
// from the plant, the sensor or the controller ends the run with that part's
// fault and its message as the reason; what was recorded so far is kept.
ClosedLoopResult run_closed_loop(Plant& plant, controllers::Controller& controller,
                                 sensors::Sensor& sensor,
                                 const PlantConstants& controller_constants,
                                 const ClosedLoopOptions& options);

}  // namespace wiper::closed_loop

#pragma once
// The plant a scenario's loop drives and the impact sensor that listens to
// it (sensors/sensor.h), as `sensor.kind` asks:
//   - contact: the plant itself, and the contact-event sensor that hears its
//     true impacts (sensors/impact_sensor.h);
//   - accelerometer: the Wiper physics plant seen one physics step at a time
//     through its tap (physics/arm_step_tap.h), whose arm rates and drive
//     accelerations feed the accelerometer (sensors/accelerometer_sensor.h).
//     The loader refuses it on any other plant (scenario/read_sensor.cc).

#include <memory>

#include "controllers/controller.h"
#include "plant/plant.h"
#include "physics/arm_step_tap.h"
#include "scenario/scenario.h"
#include "sensors/sensor.h"

namespace wiper::runner {

struct SensedPlant {
  std::unique_ptr<Plant> plant;  // the simulation itself (its records of the truth)
  std::unique_ptr<physics::ArmStepTap> tap;        // accelerometer only
  std::unique_ptr<sensors::ArmMotionFeed> feed;    // accelerometer only: the tap's samples
  std::unique_ptr<sensors::Sensor> sensor;
  // What the loop advances: the tap where there is one (it forwards everything).
  Plant& loop_plant() { return tap ? static_cast<Plant&>(*tap) : *plant; }
};

// As build_plant (plant_builder.h), with the sensor; throws as it does.
SensedPlant build_sensed_plant(const scenario::Scenario& scenario, const ArmCommand* first_command);

}  // namespace wiper::runner

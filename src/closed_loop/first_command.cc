#include "closed_loop/first_command.h"

#include <exception>
#include <string>

namespace wiper::closed_loop {

ArmCommand first_command(controllers::Controller& controller, const PlantConstants& controller_constants,
                         double t0_s) {
  ArmCommand first;
  try {
    controller.reset(controller_constants, t0_s);
    ArmMeasurement at_start;
    at_start.t_s = t0_s;
    first = controller.on_tick(at_start);
  } catch (const std::exception& error) {
    throw ControllerStartFailure(std::string("the controller failed before the run: ") + error.what());
  }
  if (!is_finite(first, controller_constants.arm_count))
    throw ControllerStartFailure("the controller's first command is not finite");
  return first;
}

}  // namespace wiper::closed_loop

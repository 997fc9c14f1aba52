#pragma once
// The controller's first command, asked before the run: a plant whose arms
// have inertia starts them where that command puts them, at its rate (a real
// servo started at rest spends its first second catching up, docs/physics.md).
// The controller is reset for it, and is reset again when the loop starts.

#include <stdexcept>

#include "controllers/controller.h"
#include "core/control_types.h"

namespace wiper::closed_loop {

// The controller failed (threw, or commanded a non-finite position) when asked
// for its first command: a controller fault, before any step.
class ControllerStartFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// reset(constants, t0_s), then on_tick at t0_s with the arms' measurement
// zeroed (the arms have no measurement before they exist). Throws
// ControllerStartFailure.
ArmCommand first_command(controllers::Controller& controller, const PlantConstants& controller_constants,
                         double t0_s);

}  // namespace wiper::closed_loop

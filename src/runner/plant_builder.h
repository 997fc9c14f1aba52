#pragma once
// Builds the plant a scenario asks for, in its initial state: the analytic
// plants (maps and exact models) and the physics plant behind one interface.

#include <memory>
#include <stdexcept>

#include "controllers/controller.h"
#include "plant/plant.h"
#include "physics/physics_model.h"
#include "scenario/scenario.h"

namespace wiper::runner {

// Throws ParameterError when the initial condition does not suit the backend
// (e.g. a free throw on the rotational map, which needs a post-impact state).
// With a controller, the arms of the physics and exact-planar plants start
// where its first command puts them, at its rate (else a real servo spends its
// first second catching up, docs/physics.md); the controller is reset for that
// and must be reset again before the run (run_closed_loop does). A controller
// that fails then throws ControllerStartFailure.
// The controller failed (threw, or commanded a non-finite position) when asked
// for its first command: a controller fault, before any step.
class ControllerStartFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The Bullet model of a Wiper scenario on the physics backend: geometry,
// materials, motors, the step at the control period. Validated.
physics::PhysicsModel physics_model(const scenario::Scenario& scenario);

std::unique_ptr<Plant> build_plant(const scenario::Scenario& scenario,
                                   controllers::Controller* first_command_from = nullptr);

}  // namespace wiper::closed_loopner

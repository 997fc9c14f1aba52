#pragma once
// Builds the plant a scenario asks for, in its initial state: the analytic
// plants (maps and exact models) and the physics plant behind one interface.

#include <memory>
#include <stdexcept>
#include <vector>

#include "controllers/controller.h"
#include "plant/plant.h"
#include "physics/physics_model.h"
#include "physics/physics_plant.h"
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

// The builder of each (plant kind, backend) that runs: scenario/backends.h's
// table lists the pairs a file may name and which of them run, and
// tests/runner/plant_factories_test.cc checks that this table has a factory
// for exactly those.
using PlantFactory = std::unique_ptr<Plant> (*)(const scenario::Scenario&, controllers::Controller*);
struct PlantFactoryEntry {
  PlantKind kind;
  scenario::Backend backend;
  PlantFactory build;
};
const std::vector<PlantFactoryEntry>& plant_factories();

// The Wiper physics plant as itself, for what listens to its steps (the
// accelerometer, runner/sensed_plant.h); the table's (wiper, physics) entry.
std::unique_ptr<physics::PhysicsPlant> build_wiper_physics_plant(const scenario::Scenario& scenario,
                                                                 controllers::Controller* first_command_from);

}  // namespace wiper::runner

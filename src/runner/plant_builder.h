#pragma once
// Builds the plant a scenario asks for, in its initial state: the analytic
// plants (maps and exact models) and the physics plant behind one interface.

#include <memory>
#include <optional>
#include <vector>

#include "closed_loop/first_command.h"
#include "controllers/controller.h"
#include "plant/plant.h"
#include "physics/physics_model.h"
#include "physics/physics_plant.h"
#include "scenario/scenario.h"

namespace wiper::runner {

// The Bullet model of a Wiper scenario on the physics backend: geometry,
// materials, motors, the step at the control period. Validated.
physics::PhysicsModel physics_model(const scenario::Scenario& scenario);

// Throws ParameterError when the initial condition does not suit the backend
// (e.g. a free throw on the rotational map, which needs a post-impact state).
// With a first command, the arms of the plants whose arms have inertia (the
// physics plants and the exact planar model) start where it puts them, at its
// rate, clamped to their range; without, at rest at 0.
std::unique_ptr<Plant> build_plant(const scenario::Scenario& scenario, const ArmCommand* first_command = nullptr);

// The instant the scenario's plant starts at (the throw's, or the orbit's
// impact for a Wiper started on its orbit).
double start_time_s(const scenario::Scenario& scenario);

// The runner's question before building the plant: the controller's first
// command (closed_loop/first_command.h) when this scenario's plant starts its
// arms on it, none otherwise. Throws closed_loop::ControllerStartFailure.
std::optional<ArmCommand> first_command_for(const scenario::Scenario& scenario, controllers::Controller& controller);

// The builder of each (plant kind, backend) that runs: scenario/backends.h's
// table lists the pairs a file may name and which of them run, and
// tests/runner/plant_factories_test.cc checks that this table has a factory
// for exactly those.
using PlantFactory = std::unique_ptr<Plant> (*)(const scenario::Scenario&, const ArmCommand* first_command);
struct PlantFactoryEntry {
  PlantKind kind;
  scenario::Backend backend;
  PlantFactory build;
  bool arms_start_on_first_command;  // the arms have inertia (first_command_for)
};
const std::vector<PlantFactoryEntry>& plant_factories();

// The Wiper physics plant as itself, for what listens to its steps (the
// accelerometer, runner/sensed_plant.h); the table's (wiper, physics) entry.
std::unique_ptr<physics::PhysicsPlant> build_wiper_physics_plant(const scenario::Scenario& scenario,
                                                                 const ArmCommand* first_command);

}  // namespace wiper::runner

#pragma once
// Builds the plant a scenario asks for, in its initial state: the analytic
// plants (maps and exact models) and the physics plant behind one interface.

#include <memory>

#include "core/plant.h"
#include "scenario/scenario.h"

namespace wiper::runner {

// Throws ParameterError when the initial condition does not suit the backend
// (e.g. a free throw on the rotational map, which needs a post-impact state).
std::unique_ptr<Plant> build_plant(const scenario::Scenario& scenario);

}  // namespace wiper::runner

#pragma once
// What `wiper compare` runs: the physics plant of a scenario in its initial
// state, its controller and sensor, the loop's limits, and, when the
// controller is the open-loop sinusoid (6.62), the period-one orbit it aims at
// (the fixed point the steady state and the Jacobian are compared with).
//
// Scenario to setup: the scenario must use the physics backend for Wiper.
// `initial.throw` throws the puck at t = 0; `initial.orbit` starts it on the
// orbit's fixed point (Vn and R scaled by 1 + perturbation, as the map plant
// does), in flight from the orbit's last impact before t = 0.

#include <optional>
#include <string>

#include "analytic/planar_model.h"
#include "analytic/wedge_orbits.h"
#include "controllers/registry.h"
#include "core/control_types.h"
#include "physics/physics_plant.h"
#include "closed_loop/closed_loop.h"
#include "scenario/scenario.h"
#include "sensors/impact_sensor.h"

namespace wiper::compare {

// The sinusoid's period-one orbit in the physics' time: the arms' phase is
// omega t + phase_offset, the right impacts at phase phi_right (mod 2 pi), the
// left ones at phi_left = phi_right + (2m - 1) pi.
struct SinusoidOrbit {
  analytic::SinusoidalOrbit orbit;   // (6.58), (6.62), on the map's model
  double phase_offset_rad = 0;       // the controller's phi0
  double impact_phase(Edge edge) const;
  // The analytic time of the return map (return_map.h), whose sinusoid has no offset.
  double analytic_time(double t_s) const { return t_s + phase_offset_rad / orbit.kinematics.omega_radps; }
};

struct CompareSetup {
  std::string name;
  physics::PhysicsPlantConfig plant;       // the physics plant in its initial state
  controllers::ControllerSpec controller;
  PlantConstants controller_constants;     // what the controller is told
  sensors::ImpactSensorModel sensor;
  closed_loop::ClosedLoopOptions loop;
  std::optional<SinusoidOrbit> orbit;      // empty: no orbit to compare with...
  std::string orbit_note;                  // ...and why
};

// Throws ParameterError when the scenario is not a physics run of Wiper, or
// starts on an orbit it does not define.
CompareSetup compare_setup(const scenario::Scenario& scenario);

// The exact planar model of a physics model: same geometry (puck radius and
// pivots included), e and plane gravity.
analytic::PlanarModel planar_model_of(const physics::PhysicsModel& model);

// The orbit the sinusoidal controller of `spec` aims at on `model`, or why none:
// another controller, estimates that differ from the plant's (the sinusoid's
// offsets then miss the true orbit), or an amplitude below the orbit's minimum.
std::optional<SinusoidOrbit> sinusoid_orbit(const analytic::PlanarModel& model,
                                            const controllers::ControllerSpec& spec,
                                            const PlantConstants& estimates, std::string& note);

// Puts the puck on `orbit` (Vn, R scaled by 1 + perturbation) in flight at
// setup.plant.t0_s, from the orbit's last impact before it.
void start_on_orbit(CompareSetup& setup, const SinusoidOrbit& orbit, double perturbation);

// Starts the arms where the controller's first command puts them, at its rate
// (docs/physics.md: else the servo saturates for about a second).
void start_arms_on_first_command(CompareSetup& setup);

}  // namespace wiper::compare

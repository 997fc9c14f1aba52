#pragma once
// Setups for the compare tests: Wiper's default machine (theta 40 deg, pivots
// 10 cm apart, 3 cm puck, 0.6 m arms, 1 kHz) under the sinusoid at omega =
// 2 pi rad/s, whose period-one orbit meets the arms 0.31 m from the pivots,
// with e = 0.95 so that the orbit exists down to A = 1 deg (the minimum of
// (6.58) is 0.78 deg at 40 deg).

#include <string>

#include "analysis/compare/compare_setup.h"
#include "core/units.h"
#include "physics/physics_plant.h"

namespace wiper::compare::test {

inline constexpr double kOmega = 2.0 * kPi;
inline constexpr double kRestitution = 0.95;

inline CompareSetup sinusoid_setup(physics::PhysicsMode mode, double amplitude_deg, int impacts,
                                   double perturbation = 0.01) {
  CompareSetup setup;
  setup.name = "test";
  setup.plant.model.mode = mode;
  setup.plant.model.contact.restitution = kRestitution;
  setup.controller.name = "sinusoidal";
  setup.controller.parameters = {{"amplitude_deg", std::to_string(amplitude_deg)},
                                 {"omega_radps", std::to_string(kOmega)}};
  setup.controller_constants = physics::PhysicsPlant(setup.plant).nominal_constants();
  setup.loop.tick_s = setup.plant.model.step_s;
  setup.loop.duration_s = 1e6;
  setup.loop.max_impacts = impacts;
  setup.orbit = sinusoid_orbit(planar_model_of(setup.plant.model), setup.controller,
                               setup.controller_constants, setup.orbit_note);
  if (setup.orbit) start_on_orbit(setup, *setup.orbit, perturbation);
  start_arms_on_first_command(setup);
  return setup;
}

}  // namespace wiper::compare::test

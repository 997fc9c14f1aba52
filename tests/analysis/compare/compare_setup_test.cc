// A scenario becomes a compare setup: the bundled ideal-mode scenario, and the
// refusal of a scenario that does not run the physics.
#include "analysis/compare/compare_setup.h"

#include <gtest/gtest.h>

#include "analytic/planar_dynamics.h"
#include "core/parameter_error.h"
#include "core/units.h"
#include "scenario/loader.h"

namespace wiper::compare {
namespace {

const std::string kScenarios = WIPER_SCENARIO_DIR;

TEST(CompareSetupFromScenario, BundledIdealScenarioStartsInFlightNearTheOrbit) {
  const scenario::Scenario s = scenario::load_scenario(kScenarios + "/compare_period_one_ideal.yaml");
  const CompareSetup setup = compare_setup(s);
  EXPECT_EQ(setup.plant.model.mode, physics::PhysicsMode::kIdeal);
  ASSERT_TRUE(setup.orbit) << setup.orbit_note;
  EXPECT_NEAR(setup.orbit->orbit.amplitude, 3.0 * kPi / 180, 1e-15);
  EXPECT_EQ(setup.loop.max_impacts, 200);
  // In flight inside the wedge: the exact planar model finds an impact from it.
  const analytic::PlanarModel model = planar_model_of(setup.plant.model);
  const analytic::FixedMotion rest;
  const analytic::PlanarEvent next = analytic::next_impact(
      model, {&rest, &rest}, {setup.plant.t0_s, setup.plant.puck.position, setup.plant.puck.velocity, std::nullopt});
  EXPECT_EQ(next.status, analytic::PlanarStatus::kImpact) << next.reason;
  // The arms start on the sinusoid's first command, at its rate.
  EXPECT_GT(setup.plant.arms[0].velocity, 0.0);
}

TEST(CompareSetupFromScenario, RefusesAScenarioThatDoesNotRunThePhysics) {
  const scenario::Scenario s = scenario::load_scenario(kScenarios + "/wiper_period_one_open_loop.yaml");
  EXPECT_THROW(compare_setup(s), ParameterError);
}

}  // namespace
}  // namespace wiper::compare

// run_compare on the ideal physics plant (infinite-mass arms on their
// commands, Newton's law, no friction), the machine's geometry, the sinusoid's
// period-one orbit at e = 0.95, omega = 2 pi rad/s (compare_harness.h).
//
// Measured (1 kHz; 60 impacts from 1% off the orbit unless said):
//   exact planar, every quantity:          max relative error 5e-14 to 1e-13
//   map B~, machine geometry (d = 10 cm):  v after 7.8e-3 (A 1), 1.0e-2 (A 3),
//                                          2.2e-2 (A 9 deg) m/s: no shrinking with A
//   map B~, lever-exact geometry (d = 2 r cos theta), A 3 deg: time 2.5e-4 s
//     at 1%, 2.5e-5 at 0.1%, 2.5e-6 at 0.01%: first order in the distance
//     from the orbit
//   eigenvalues, A 3 deg: physics = exact planar to 1e-6, radius 0.9763;
//     the map's 0.9881; A 9 deg: physics 0.975 (stable), map 1.33 (unstable)
#include "analysis/compare/compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "compare_harness.h"

namespace wiper::compare {
namespace {

using physics::PhysicsMode;

CompareResult run(CompareSetup setup, bool jacobian = false) {
  CompareOptions options;
  options.jacobian = jacobian;
  return run_compare(setup, options);
}

// The geometry in which the map's lever arm is exact: with d = 2 r cos(theta)
// the virtual vertex (planar_projection.h) sits on the pivots' normals, so a
// contact R cos(theta) from it along the arm is that far from the pivot too,
// and the arm's speed there is the map's R mu_dot (6.59).
CompareSetup lever_exact(double amplitude_deg, int impacts, double perturbation) {
  CompareSetup setup = test::sinusoid_setup(PhysicsMode::kIdeal, amplitude_deg, impacts, perturbation);
  physics::PhysicsModel& model = setup.plant.model;
  model.pivot_separation_m = 2 * model.puck.radius_m * std::cos(model.theta_rad);
  setup.orbit = sinusoid_orbit(planar_model_of(model), setup.controller, setup.controller_constants, setup.orbit_note);
  start_on_orbit(setup, *setup.orbit, perturbation);
  start_arms_on_first_command(setup);
  return setup;
}

TEST(CompareIdeal, ExactPlanarModelPredictsEveryImpactToRounding) {
  const CompareResult r = run(test::sinusoid_setup(PhysicsMode::kIdeal, 3.0, 60));
  ASSERT_EQ(r.loop.outcome, closed_loop::RunOutcome::kCompleted) << r.loop.reason;
  ASSERT_EQ(r.records.size(), 60u);
  const ModelErrorStatistics& s = r.planar_errors;
  EXPECT_EQ(s.predicted, 59);
  EXPECT_EQ(s.failed, 0);
  std::printf("exact planar: relative time %.3g position %.3g v before %.3g v after %.3g\n", s.time.max_relative,
              s.position.max_relative, s.velocity_before.max_relative, s.velocity_after.max_relative);
  for (const ErrorStatistics* e : {&s.time, &s.position, &s.velocity_before, &s.velocity_after})
    EXPECT_LT(e->max_relative, 1e-11);
  // The map, from the same states, is far off: the comparison can tell them apart.
  EXPECT_EQ(r.map_errors.predicted, 59);
  EXPECT_GT(r.map_errors.velocity_after.max_relative, 1e-4);
}

// On the machine the map's error does not shrink with A. The map pushes the
// puck with the speed of the arm's point R cos(theta) from the virtual vertex;
// the real contact is 4 cm nearer the pivot, a fixed fraction of the push,
// and the push itself, the edge speed that balances the energy lost at
// impact, does not depend on A (6.55). The brief's expectation (errors that
// shrink with A) does not reproduce; see docs/compare.md.
TEST(CompareIdeal, MapErrorOnTheMachineDoesNotShrinkWithTheAmplitude) {
  double error[2] = {0, 0};
  const double amplitudes_deg[2] = {1.0, 3.0};
  for (int i = 0; i < 2; ++i) {
    const CompareResult r = run(test::sinusoid_setup(PhysicsMode::kIdeal, amplitudes_deg[i], 60));
    ASSERT_EQ(r.map_errors.predicted, 59) << amplitudes_deg[i];
    error[i] = r.map_errors.velocity_after.max_abs;
    std::printf("machine geometry, A %g deg: map v-after error %.3g m/s\n", amplitudes_deg[i], error[i]);
  }
  // Errors proportional to A would make the ratio 1/3.
  EXPECT_GT(error[0] / error[1], 0.5);
  EXPECT_GT(error[0], 1e-3);
}

// Where the lever is exact the map's error is what the small-amplitude
// assumption leaves: the arm's displacement at an impact off the orbit's
// phase, first order in the distance from the orbit (on the orbit mu = 0 at
// every impact and the map is exact).
TEST(CompareIdeal, MapErrorIsFirstOrderInTheDistanceFromTheOrbit) {
  const CompareResult far = run(lever_exact(3.0, 20, 1e-2));
  const CompareResult near = run(lever_exact(3.0, 20, 1e-3));
  ASSERT_EQ(far.map_errors.predicted, 19);
  ASSERT_EQ(near.map_errors.predicted, 19);
  const double ratio = far.map_errors.time.max_abs / near.map_errors.time.max_abs;
  std::printf("lever-exact, A 3 deg: map time error %.3g s at 1%%, %.3g s at 0.1%% (ratio %.3g)\n",
              far.map_errors.time.max_abs, near.map_errors.time.max_abs, ratio);
  EXPECT_NEAR(ratio, 10.0, 2.0);
  const CompareResult on = run(lever_exact(3.0, 20, 0.0));
  EXPECT_LT(on.map_errors.velocity_after.max_relative, 1e-5);
}

void print_spectra(const JacobianComparison& j) {
  for (std::size_t i = 0; i < j.analytic.eigenvalues.size(); ++i)
    std::printf("  physics %9.6f %+9.6fi   planar %9.6f %+9.6fi   map %9.6f %+9.6fi\n",
                j.physics.spectrum.eigenvalues[i].real(), j.physics.spectrum.eigenvalues[i].imag(),
                j.planar.spectrum.eigenvalues[i].real(), j.planar.spectrum.eigenvalues[i].imag(),
                j.analytic.eigenvalues[i].real(), j.analytic.eigenvalues[i].imag());
}

TEST(CompareIdeal, PhysicsJacobianIsTheExactPlanarModelsAndNearTheMaps) {
  const CompareResult r = run(test::sinusoid_setup(PhysicsMode::kIdeal, 3.0, 40), true);
  ASSERT_TRUE(r.jacobian);
  const JacobianComparison& j = *r.jacobian;
  ASSERT_TRUE(j.physics.ok) << j.physics.reason;
  ASSERT_TRUE(j.planar.ok) << j.planar.reason;
  print_spectra(j);
  // A shot restarts the run exactly, and Newton lands on the fixed point.
  EXPECT_LT(j.physics_shot_error, 1e-10);
  EXPECT_LT(j.physics.residual, 1e-11);
  EXPECT_LT((j.physics.fixed_point - j.planar.fixed_point).cwiseAbs().maxCoeff(), 1e-9);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_LT(std::abs(j.physics.spectrum.eigenvalues[i] - j.planar.spectrum.eigenvalues[i]), 1e-6) << i;
  // det J = e for the map (docs/theory-notes.md); the planar model's is not
  // bound to it, but it is near: the physics moves the same puck.
  EXPECT_NEAR(j.physics.jacobian.determinant(), test::kRestitution, 0.05);
  EXPECT_EQ(j.physics.spectrum.verdict, j.analytic.verdict);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_LT(std::abs(j.physics.spectrum.eigenvalues[i] - j.analytic.eigenvalues[i]), 0.1) << i;
}

// At A = 9 deg the map calls the orbit unstable (spectral radius 1.33); the
// machine, whose contacts are nearer the pivots than the map assumes, holds it.
TEST(CompareIdeal, AtNineDegreesThePhysicsOrbitIsStableWhereTheMapsIsNot) {
  const CompareResult r = run(test::sinusoid_setup(PhysicsMode::kIdeal, 9.0, 60), true);
  ASSERT_EQ(r.loop.outcome, closed_loop::RunOutcome::kCompleted) << r.loop.reason;
  ASSERT_TRUE(r.jacobian);
  ASSERT_TRUE(r.jacobian->physics.ok) << r.jacobian->physics.reason;
  print_spectra(*r.jacobian);
  EXPECT_EQ(r.jacobian->analytic.verdict, analytic::Verdict::kUnstable);
  EXPECT_EQ(r.jacobian->physics.spectrum.verdict, analytic::Verdict::kExponentiallyStable);
  EXPECT_LT(r.jacobian->physics.residual, 1e-10);
}

TEST(CompareSetupChecks, AnotherControllerHasNoOrbitAndNoJacobian) {
  CompareSetup setup = test::sinusoid_setup(PhysicsMode::kIdeal, 3.0, 12);
  setup.controller.parameters["amplitude_deg"] = "0.5";  // below the orbit's minimum, 0.78 deg
  std::string note;
  EXPECT_FALSE(sinusoid_orbit(planar_model_of(setup.plant.model), setup.controller, setup.controller_constants, note));
  EXPECT_NE(note.find("no period-one orbit"), std::string::npos) << note;
  setup.controller.name = "wiper-mirror";
  EXPECT_FALSE(sinusoid_orbit(planar_model_of(setup.plant.model), setup.controller, setup.controller_constants, note));
  EXPECT_NE(note.find("not the open-loop sinusoid"), std::string::npos) << note;
}

}  // namespace
}  // namespace wiper::compare

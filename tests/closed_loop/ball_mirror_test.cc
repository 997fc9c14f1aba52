// The blind mirror law (4.16) on the exact ball: it regulates the energy to
// E_rho from impact times alone, and never puts the paddle above the ball.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analytic/plants.h"
#include "controllers/ball_controller.h"
#include "controllers/registry.h"
#include "closed_loop/closed_loop.h"

namespace wiper::closed_loop {
namespace {

constexpr double kG = 9.81;

ClosedLoopResult run_mirror(const std::string& kappa1, double e_plant, int impacts,
                            controllers::BallAxisStatus* status = nullptr) {
  analytic::BallPlantConfig config;
  config.model.g_mps2 = kG;
  config.model.restitution = e_plant;
  config.ball_height_m = 0.3;
  config.ball_velocity_mps = 6.0;
  analytic::BallPlant plant(config);
  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  controllers::ControllerSpec spec;
  spec.name = "blind_mirror";
  spec.parameters = {{"kappa1", kappa1}};
  spec.reference = controllers::ReferenceSchedule({{1, 0.0, kG / 2, {}}});
  auto controller = registry.create(spec, PlantKind::kBall);
  PlantConstants constants = plant.nominal_constants();
  constants.restitution = 0.7;
  sensors::ImpactSensor sensor({}, 1);
  ClosedLoopOptions options;
  options.max_impacts = impacts;
  options.duration_s = 5.0 * impacts;
  const ClosedLoopResult result = run_closed_loop(plant, *controller, sensor, constants, options);
  if (status) *status = dynamic_cast<controllers::BallController&>(*controller).status();
  return result;
}

double post_impact_velocity(const TrueImpact& impact) {
  return impact.normal_velocity_after + impact.arm_velocity;
}

// From the perturbed start of Fig. 4.3 the energy converges to E_rho: impacts
// at the mirror's origin s = 0 with v -> v_rho = g/2. Linearised about the
// orbit, v[k+1] - v* = lambda (v[k] - v*) with lambda = 1 - (1+e) kappa1 v*^2
// ((4.16) with the impact rule (3.5)): -0.023 for kappa1 = 0.025 (nearly
// deadbeat: the thesis's choice), -0.64 for 0.04, and -3.1 (unstable) for 0.1.
TEST(MirrorClosedLoop, ConvergesToTheReferenceEnergyAtTheRateOfItsLinearisation) {
  const double e = 0.7, v_star = kG / 2;
  for (const double kappa1 : {0.025, 0.04, 0.1}) {
    controllers::BallAxisStatus status;
    const ClosedLoopResult result = run_mirror(std::to_string(kappa1), e, 60, &status);
    ASSERT_EQ(result.outcome, RunOutcome::kCompleted) << result.reason;
    ASSERT_EQ(result.true_impacts.size(), 60u);
    int approaching = 0;
    for (const TrueImpact& impact : result.true_impacts) approaching += impact.normal_velocity_before < 0;
    const auto error = [&](int k) { return post_impact_velocity(result.true_impacts[k - 1]) / v_star - 1.0; };
    const double lambda = 1.0 - (1.0 + e) * kappa1 * v_star * v_star;
    // The measured ratio of successive errors, where they are small but above rounding.
    double ratio = 0;
    for (int k = 4; k <= 60; ++k)
      if (std::abs(error(k - 1)) < 1e-2 && std::abs(error(k - 1)) > 1e-8) ratio = error(k) / error(k - 1);
    std::printf("[measured] kappa1 = %.3f: v/v* - 1 = %.3g at k = 10, %.3g at k = 60; error ratio %.4f "
                "(linearisation %.4f); s[60] = %.2g m\n",
                kappa1, error(10), error(60), ratio, lambda, result.true_impacts.back().arm_position);
    EXPECT_EQ(approaching, 60) << "every impact must be the ball falling onto the paddle";
    if (std::abs(lambda) < 1) {
      EXPECT_LT(std::abs(error(60)), 1e-9);
      EXPECT_NEAR(result.true_impacts.back().arm_position, 0.0, 1e-9);  // impacts where beta = s_rho
      EXPECT_EQ(status.faults, 0);
      EXPECT_NEAR(ratio, lambda, 0.02);
    } else {
      EXPECT_GT(std::abs(error(60)), 0.05) << "the linearisation says it cannot converge";
    }
  }
}

// The mirror law has no acceleration to tune: with e estimated 0.7 and true 0.5
// its biased observer and mirror gain let the energy sink to a low orbit.
TEST(MirrorClosedLoop, LosesMostOfTheEnergyUnderAWrongRestitution) {
  const ClosedLoopResult result = run_mirror("0.025", 0.5, 80);
  ASSERT_EQ(result.outcome, RunOutcome::kCompleted) << result.reason;
  const double last = post_impact_velocity(result.true_impacts.back());
  const double before = post_impact_velocity(result.true_impacts[result.true_impacts.size() - 2]);
  std::printf("[measured] blind mirror, e 0.7 estimated, 0.5 true: v/v* - 1 = %.4f at k = 80 "
              "(change over the last impact %.2g m/s)\n", last / (kG / 2) - 1, last - before);
  EXPECT_NEAR(last, before, 1e-3);          // settling
  EXPECT_LT(last / (kG / 2) - 1, -0.5);     // far below the reference
}

}  // namespace
}  // namespace wiper::closed_loop

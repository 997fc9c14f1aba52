// The blind deadbeat law on the exact ball (Sections 4.2.5, 4.3.2, 4.3.3):
// Proposition 1 and Fig. 4.3, the static errors of Fig. 4.4, the integral form.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "analytic/plants.h"
#include "controllers/ball_controller.h"
#include "controllers/registry.h"
#include "closed_loop/closed_loop.h"

namespace wiper::closed_loop {
namespace {

constexpr double kG = 9.81;

struct BallImpactTruth {
  double t, s, v;  // impact time, position, post-impact velocity of the ball
};

struct BallRun {
  ClosedLoopResult result;
  std::vector<BallImpactTruth> impacts;
  controllers::BallAxisStatus status;
};

BallRun run_ball(const controllers::ControllerSpec& spec, double e_plant, double e_controller,
                 double s0, double v0, int impacts, double paddle_range = 5.0) {
  analytic::BallPlantConfig config;
  config.model.g_mps2 = kG;
  config.model.restitution = e_plant;
  config.paddle_min_m = -paddle_range;
  config.paddle_max_m = paddle_range;
  config.ball_height_m = s0;
  config.ball_velocity_mps = v0;
  analytic::BallPlant plant(config);
  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  auto controller = registry.create(spec, PlantKind::kBall);
  PlantConstants constants = plant.nominal_constants();
  constants.restitution = e_controller;
  sensors::ImpactSensor sensor({}, 1);
  ClosedLoopOptions options;
  options.duration_s = 10.0 * impacts;
  options.max_impacts = impacts;
  BallRun run;
  run.result = run_closed_loop(plant, *controller, sensor, constants, options);
  for (const TrueImpact& impact : run.result.true_impacts)
    run.impacts.push_back(
        {impact.t_s, impact.arm_position, impact.normal_velocity_after + impact.arm_velocity});
  run.status = dynamic_cast<controllers::BallController&>(*controller).status();
  return run;
}

controllers::ControllerSpec deadbeat(const std::string& gamma,
                                     std::vector<controllers::ReferenceSegment> reference) {
  controllers::ControllerSpec spec;
  spec.name = "deadbeat";
  spec.parameters = {{"gamma_mps2", gamma}};
  spec.reference = controllers::ReferenceSchedule(std::move(reference));
  return spec;
}

// Proposition 1 and Fig. 4.3: thrown from s = 0.3 m at 6 m/s, the ball is on the
// reference from the 3rd measured impact (the 1st is k = 1: the observer needs
// two), and on the new reference at the 7th impact, where it changes.
TEST(DeadbeatProposition1, ReachesTheReferenceAtTheThirdImpactAndFollowsItsChange) {
  // The default paddle range (0.5 m) clamps the quadratics' start, not their end.
  for (const std::string gamma : {"gamma_dyn", "-3", "gamma_stat", "gamma_dyn@0.5"}) {
    const bool narrow = gamma.find('@') != std::string::npos;
    const BallRun run = run_ball(deadbeat(gamma.substr(0, gamma.find('@')),
                                          {{1, 0.0, kG / 2, {}}, {7, 0.2, 0.6 * kG, {}}}),
                                 0.7, 0.7, 0.3, 6.0, 12, narrow ? 0.5 : 5.0);
    ASSERT_EQ(run.result.outcome, RunOutcome::kCompleted) << run.result.reason;
    ASSERT_EQ(run.impacts.size(), 12u);
    double worst = 0;
    for (size_t i = 0; i < run.impacts.size(); ++i) {
      const int k = static_cast<int>(i) + 1;
      const double s_rho = k < 7 ? 0.0 : 0.2, v_rho = k < 7 ? kG / 2 : 0.6 * kG;
      const double error = std::max(std::abs(run.impacts[i].s - s_rho),
                                    std::abs(run.impacts[i].v - v_rho));
      if (k >= 3) worst = std::max(worst, error);
      if (k == 2) {
        EXPECT_GT(error, 1e-3) << "the start was not perturbed";
      }
    }
    std::printf("[measured] gamma = %s: k = 2 off by s %.3g m, v %.3g m/s; largest error at k >= 3: %.3g\n",
                gamma.c_str(), run.impacts[1].s, run.impacts[1].v - kG / 2, worst);
    EXPECT_LT(worst, 1e-9) << gamma;
    EXPECT_EQ(run.status.faults, 0);
    EXPECT_EQ(run.status.rejected, 0);
  }
}

// The steady state of (4.15) with gamma_stat on a ball whose true e differs:
// v = v* (flight 2 v*/g), the paddle's rate at impact s_dot = (1-e_t)/(1+e_t) v* (3.5),
// the observer's v_hat = e v* + (1+e) s_dot (4.14), and the impact height s
// where the quadratic (4.7) planned from v_hat meets the ball one flight later.
// Solved by bisection: the nonlinear counterpart of (4.18)'s static gain.
double static_position_error(double e, double e_true, double v_star) {
  const double gamma = -(1 + e * e) / ((1 + e) * (1 + e)) * kG, flight = 2 * v_star / kG;
  const double v_hat = e * v_star + (1 + e) * (1 - e_true) / (1 + e_true) * v_star;
  const auto residual = [&](double s) {
    const double q = std::sqrt(v_hat * v_hat + 2 * kG * s);
    const double tau = flight - (v_hat + q) / kG;  // actual minus planned impact time
    return (v_star - e * q) / (1 + e) * tau + gamma / 2 * tau * tau - s;
  };
  double lo = -1.0, hi = 0.3;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((residual(mid) < 0) == (residual(lo) < 0) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Fig. 4.4: e estimated 0.7, true 0.5, gamma_stat. The post-impact velocity
// converges to v_rho (the zero of (4.19) at z = +1, misprint 3), while the
// impact position keeps a static error. (4.18)'s static gain 2 (1-e)/(1+e) is
// linear in Delta e: it predicts g ds / v*^2 = -0.0706 for Delta e = -0.2, the
// loop settles at -0.0981 (the nonlinear steady state); for Delta e = -0.02 the
// two agree to 3 %.
TEST(DeadbeatFigure44, GammaStatRejectsAStaticErrorOfEOnVelocityNotOnPosition) {
  const double e = 0.7, v_star = kG / 2;
  for (const double e_true : {0.5, 0.68}) {
    const double de = e_true - e;
    const BallRun run =
        run_ball(deadbeat("gamma_stat", {{1, 0.0, v_star, {}}}), e_true, e, 0.0, v_star, 80);
    ASSERT_EQ(run.result.outcome, RunOutcome::kCompleted) << run.result.reason;
    ASSERT_EQ(run.impacts.size(), 80u);
    const BallImpactTruth& last = run.impacts.back();
    const double scaled_ds = kG * last.s / (v_star * v_star);
    const double linear = 2.0 * (1.0 - e) / (1.0 + e) * de;  // (4.18), static gain
    const double nonlinear = kG * static_position_error(e, e_true, v_star) / (v_star * v_star);
    std::printf("[measured] Delta e = %.2f: k = 80: v/v* - 1 = %.3g, g s/v*^2 = %.5f "
                "(linear (4.18): %.5f, nonlinear steady state: %.5f), s = %.4f m; k = 3: v/v* - 1 = %.3g\n",
                de, last.v / v_star - 1.0, scaled_ds, linear, nonlinear, last.s,
                run.impacts[2].v / v_star - 1.0);
    EXPECT_EQ(run.status.faults, 0);
    EXPECT_NEAR(last.v / v_star, 1.0, 1e-6);
    EXPECT_NEAR(run.impacts[78].s, last.s, 1e-6);  // a static error, not a drift
    EXPECT_NEAR(scaled_ds, nonlinear, 1e-6);
    EXPECT_NEAR(scaled_ds, linear, (std::abs(de) < 0.05 ? 0.05 : 0.45) * std::abs(linear));
  }
  // gamma = 0 does not reject it: the static gain of (4.19) at z = 1 is 2/(1+e) (1 + e^2).
  const BallRun zero = run_ball(deadbeat("0", {{1, 0.0, v_star, {}}}), 0.5, e, 0.0, v_star, 80);
  ASSERT_EQ(zero.result.outcome, RunOutcome::kCompleted) << zero.result.reason;
  const double dv_zero = zero.impacts.back().v / v_star - 1.0;
  std::printf("[measured] gamma = 0, Delta e = -0.2: v/v* - 1 = %.4f (linear (4.19): %.4f)\n",
              dv_zero, 2.0 / (1.0 + e) * (1.0 + e * e) * (0.5 - e));
  EXPECT_LT(dv_zero, -0.05);
}

// Section 4.3.3: the integral form tracks the reference impact times, so the
// flight time (the pattern's frequency) has no static error under the same
// wrong e, and the phase to the reference stays constant.
TEST(DeadbeatIntegral, RemovesTheFlightTimeErrorOfAWrongRestitution) {
  const double v_star = kG / 2, flight = 2.0 * v_star / kG;  // (4.26)
  controllers::ControllerSpec spec = deadbeat("gamma_stat", {{1, 0.0, v_star, {flight}}});
  spec.name = "deadbeat_integral";
  const BallRun run = run_ball(spec, 0.5, 0.7, 0.0, v_star, 60);
  ASSERT_EQ(run.result.outcome, RunOutcome::kCompleted) << run.result.reason;
  ASSERT_EQ(run.impacts.size(), 60u);
  // The proportional law's flight error under the same mismatch, for scale.
  const BallRun proportional = run_ball(deadbeat("0", {{1, 0.0, v_star, {}}}), 0.5, 0.7, 0.0, v_star, 60);
  const auto flight_error = [&](const BallRun& r, size_t i) {
    return r.impacts[i].t - r.impacts[i - 1].t - flight;
  };
  const double phase_first = run.impacts[40].t - run.impacts[0].t - 40 * flight;
  const double phase_last = run.impacts[59].t - run.impacts[0].t - 59 * flight;
  std::printf("[measured] integral: flight error %.3g s at k = 60, phase %.6f s then %.6f s; "
              "proportional gamma = 0: flight error %.3g s\n",
              flight_error(run, 59), phase_first, phase_last, flight_error(proportional, 59));
  EXPECT_LT(std::abs(flight_error(run, 59)), 1e-9);
  EXPECT_NEAR(phase_last, phase_first, 1e-8);
  EXPECT_GT(std::abs(flight_error(proportional, 59)), 0.05);
}

// The same integral law on the exact model from the perturbed start of Fig. 4.3:
// deadbeat in three impacts after the observer's two (Section 4.3.3).
TEST(DeadbeatIntegral, ConvergesInThreeImpactsAfterTheObserver) {
  const double v_star = kG / 2, flight = 1.0;
  controllers::ControllerSpec spec = deadbeat("gamma_dyn", {{1, 0.0, v_star, {flight}}});
  spec.name = "deadbeat_integral";
  const BallRun run = run_ball(spec, 0.7, 0.7, 0.3, 6.0, 20);
  ASSERT_EQ(run.result.outcome, RunOutcome::kCompleted) << run.result.reason;
  int first_on_reference = 0;
  for (size_t i = 1; i < run.impacts.size(); ++i) {
    const bool on = std::abs(run.impacts[i].t - run.impacts[i - 1].t - flight) < 1e-9 &&
                    std::abs(run.impacts[i].s) < 1e-9 && std::abs(run.impacts[i].v - v_star) < 1e-9;
    if (on && first_on_reference == 0) first_on_reference = static_cast<int>(i) + 1;
    if (!on) first_on_reference = 0;
  }
  std::printf("[measured] integral from the perturbed start: on the reference from k = %d\n",
              first_on_reference);
  // k = 2 + 3: the observer's two impacts, then the integral form's three.
  EXPECT_EQ(first_on_reference, 5);
}

}  // namespace
}  // namespace wiper::closed_loop

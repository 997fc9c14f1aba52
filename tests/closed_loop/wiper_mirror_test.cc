// wiper_mirror on the rotational map: the blind mirror law of
// docs/wiper-mirror-law.md brings the puck back to the period-one orbit of its
// reference, at the rate its linearisation predicts; without the energy term
// (kappa1 = 0) the impacts are elastic and the orbit only marginally stable
// (Proposition 3).
#include <gtest/gtest.h>

#include "../analytic/wedge_test_models.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "analytic/jacobian.h"
#include "analytic/plants.h"
#include "analytic/wedge_map.h"
#include "analytic/wedge_orbits.h"
#include "controllers/registry.h"
#include "controllers/wiper_blind_controller.h"
#include "core/units.h"
#include "closed_loop/closed_loop.h"

namespace wiper::closed_loop {
namespace {

constexpr double kOmega = 1.1 * kPi, kHalfPeriod = kPi / kOmega;

// Chapter 7's experiment: theta = 40 deg, e = 0.7, the table tilted 15 deg.
analytic::WedgeModel chapter7_model() { return analytic::test::wiper_wedge(40.0, 0.7); }

struct MirrorRun {
  ClosedLoopResult result;
  std::vector<double> deviation;  // |flight - pi/omega| per impact (from the second)
};

MirrorRun run_mirror(double kappa1, double Vn_scale, int impacts) {
  analytic::WiperMapPlantConfig config;
  config.model = chapter7_model();
  const analytic::SinusoidalOrbit orbit = analytic::sinusoidal_orbit(
      config.model, analytic::Actuation::kRotational, {1, 1}, deg_to_rad(9.0), kOmega);
  config.start = analytic::orbit_state_right(orbit);
  config.start.Vn *= Vn_scale;
  analytic::WiperMapPlant plant(config);
  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  controllers::ControllerSpec spec;
  spec.name = "wiper_mirror";
  spec.parameters = {{"kappa1", std::to_string(kappa1)}};
  spec.reference = controllers::ReferenceSchedule({{1, 0.0, 0.0, {kHalfPeriod}}});
  const auto controller = registry.create(spec, PlantKind::kWiper);
  sensors::ImpactSensor sensor({}, 2);
  ClosedLoopOptions options;
  options.max_impacts = impacts;
  options.duration_s = 10.0 * impacts;
  MirrorRun run;
  run.result = run_closed_loop(plant, *controller, sensor, plant.nominal_constants(), options);
  for (size_t i = 1; i < run.result.true_impacts.size(); ++i)
    run.deviation.push_back(std::abs(run.result.true_impacts[i].t_s -
                                     run.result.true_impacts[i - 1].t_s - kHalfPeriod));
  return run;
}

// The envelope's contraction per impact between two 10-impact windows.
double contraction(const std::vector<double>& deviation, size_t from, size_t to) {
  auto envelope = [&](size_t i) {
    return *std::max_element(deviation.begin() + static_cast<long>(i),
                             deviation.begin() + static_cast<long>(i + 10));
  };
  return std::pow(envelope(to) / envelope(from), 1.0 / static_cast<double>(to - from));
}

// The law's own return map, coded here from its definition: flight (6.2) in
// the fixed wedge, then an impact at mu = 0 whose local edge speed is
// c |Vn^-|, c = (1 - e)/(1 + e) + kappa1 (|Vn*|^2 - |Vn^-|^2)/2.
double predicted_spectral_radius(double kappa1) {
  const analytic::WedgeModel model = chapter7_model();
  const analytic::SinusoidalOrbit orbit = analytic::sinusoidal_orbit(
      model, analytic::Actuation::kRotational, {1, 1}, deg_to_rad(9.0), kOmega);
  const double e = model.restitution, Vn_ref = orbit.kinematics.Vn_right;
  const analytic::VectorMap step = [&](const Eigen::VectorXd& x) {
    const analytic::WedgeFlight f = analytic::wedge_flight(model, x[0], x[1], x[2]);
    const double c = (1 - e) / (1 + e) + kappa1 * 0.5 * (Vn_ref * Vn_ref - f.Vn_before * f.Vn_before);
    return Eigen::Vector3d(f.Vr_before, e * f.Vn_before + (1 + e) * c * f.Vn_before, f.R_next);
  };
  const Eigen::Vector3d fixed(0.0, Vn_ref, orbit.kinematics.R);
  const Eigen::MatrixXd J = analytic::finite_difference_jacobian(step, fixed, Eigen::Vector3d::Ones());
  return analytic::analyse_spectrum(J).spectral_radius;
}

TEST(WiperMirror, ReturnsToTheReferenceOrbitAtItsLinearRate) {
  for (double kappa1 : {0.025, 0.05}) {
    const MirrorRun run = run_mirror(kappa1, 1.03, 120);
    ASSERT_EQ(run.result.outcome, RunOutcome::kCompleted) << run.result.reason;
    const double rate = contraction(run.deviation, 15, 45), predicted = predicted_spectral_radius(kappa1);
    double worst_angle = 0;
    for (size_t i = 12; i < run.result.true_impacts.size(); ++i)
      worst_angle = std::max(worst_angle, std::abs(run.result.true_impacts[i].arm_position));
    std::printf("[measured] wiper_mirror kappa1 = %.3f from Vn x 1.03: flight error %.1e s after "
                "120 impacts, contraction %.3f per impact (linearised law %.3f), max |mu| at "
                "closed-loop impacts %.1e rad\n", kappa1, run.deviation.back(), rate, predicted,
                worst_angle);
    EXPECT_LT(run.deviation.back(), 1e-5);  // from 3e-2 s at the start
    EXPECT_NEAR(rate, predicted, 0.03);
    EXPECT_LT(worst_angle, 1e-8);  // the mirrored distance reaches 0 at the impact
  }
}

TEST(WiperMirror, WithoutTheEnergyTermTheImpactsAreElasticAndNothingConverges) {
  const MirrorRun run = run_mirror(0.0, 1.03, 150);
  ASSERT_EQ(run.result.outcome, RunOutcome::kCompleted) << run.result.reason;
  const double rate = contraction(run.deviation, 15, 130);
  std::printf("[measured] wiper_mirror kappa1 = 0: contraction %.4f per impact (Proposition 3: "
              "marginal)\n", rate);
  EXPECT_GT(rate, 0.99);
  EXPECT_GT(run.deviation.back(), 1e-3);
}

}  // namespace
}  // namespace wiper::closed_loop

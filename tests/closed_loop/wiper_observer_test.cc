// The controller's observer (7.3) against the analytic rotational map B~
// (src/analytic): fed the map's true impact times and the arms' angle and rate
// at them, it must reproduce the map's state. Two independent codes of the
// same model (the controller's copy may not include src/analytic).
#include "controllers/wiper_observer.h"

#include <gtest/gtest.h>

#include "../analytic/wedge_test_models.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "analytic/motion.h"
#include "analytic/wedge_map.h"
#include "analytic/wedge_orbits.h"
#include "controllers/wiper_period_one.h"
#include "core/units.h"

namespace wiper::controllers {
namespace {

using analytic::Actuation;
using analytic::SinusoidalMotion;
using analytic::WedgeMapState;

struct Truth {
  std::vector<WedgeMapState> states;     // after each impact
  std::vector<WiperImpactInput> inputs;  // what the observer is told
};

// Chapter 7's experiment: theta = 40 deg, e = 0.7, the table tilted 15 deg.
analytic::WedgeModel chapter7_model() { return analytic::test::wiper_wedge(40.0, 0.7); }

PlantConstants constants_of(const analytic::WedgeModel& model) {
  PlantConstants c;
  c.g_mps2 = model.g_mps2;
  c.restitution = model.restitution;
  c.theta_rad = model.theta_rad;
  return c;
}

// Wiper under the open-loop sinusoids (6.62) at A = 9 deg, from `start`.
Truth rotational_map_run(const WedgeMapState& start, int impacts) {
  const analytic::WedgeModel model = chapter7_model();
  const double A = deg_to_rad(9.0), omega = 1.1 * kPi;
  const analytic::SinusoidalOrbit orbit =
      analytic::sinusoidal_orbit(model, Actuation::kRotational, {1, 1}, A, omega);
  const SinusoidalMotion right(A, omega, 0.0, -A * std::sin(orbit.phase_right_rad));
  const SinusoidalMotion left(-A, omega, 0.0, A * std::sin(orbit.phase_left_rad));
  const analytic::EdgeMotions motions{&right, &left};
  Truth truth;
  WedgeMapState state = start;
  for (int k = 0; k < impacts; ++k) {
    const analytic::MotionSample mu = motions.of(state.edge).at(state.t_s);
    truth.states.push_back(state);
    truth.inputs.push_back({state.t_s, index_of(state.edge), mu.position, mu.velocity});
    const analytic::MapStep step = analytic::step_rotational_map(model, motions, state);
    EXPECT_EQ(step.status, analytic::MapStatus::kOk);
    state = step.next;
  }
  return truth;
}

WedgeMapState orbit_start(double Vr_offset, double Vn_scale, double R_scale) {
  const analytic::SinusoidalOrbit orbit = analytic::sinusoidal_orbit(
      chapter7_model(), Actuation::kRotational, {1, 1}, deg_to_rad(9.0), 1.1 * kPi);
  WedgeMapState start = analytic::orbit_state_right(orbit);
  start.Vr += Vr_offset;
  start.Vn *= Vn_scale;
  start.R *= R_scale;
  return start;
}

double state_error(const WiperEstimate& estimate, const WedgeMapState& truth) {
  return std::max({std::abs(estimate.Vr - truth.Vr), std::abs(estimate.Vn - truth.Vn),
                   std::abs(estimate.R - truth.R), std::abs(estimate.t_s - truth.t_s)});
}

TEST(WiperObserver, StartUpFitThenEq73ReproduceTheRotationalMap) {
  // Off the orbit: the puck converges to it only at 0.92 per impact.
  const Truth truth = rotational_map_run(orbit_start(0.1, 1.03, 0.97), 80);
  const WiperObserver observer(constants_of(chapter7_model()));
  const std::vector<WiperImpactInput> window(truth.inputs.begin(), truth.inputs.begin() + 5);
  const WiperFit fit = observer.fit(window);
  ASSERT_TRUE(fit.ok);
  EXPECT_LT(fit.residual_s, 1e-12);
  double worst = state_error(fit.estimate, truth.states[4]), worst_flight = 0;
  WiperEstimate estimate = fit.estimate;
  for (size_t k = 5; k < truth.inputs.size(); ++k) {
    const WiperFlight flight = observer.predict(estimate);  // (7.4) against the map's next impact
    ASSERT_TRUE(flight.ok);
    worst_flight = std::max(worst_flight, std::abs(estimate.t_s + flight.time_s - truth.inputs[k].t_s));
    estimate = observer.update(estimate, truth.inputs[k]);
    worst = std::max(worst, state_error(estimate, truth.states[k]));
  }
  std::printf("[measured] observer after the 5-impact start-up, 75 impacts: state error %.2e, "
              "predicted impact time error %.2e s\n", worst, worst_flight);
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worst_flight, 1e-9);
}

TEST(WiperObserver, Eq73AloneContractsAtItsLinearRate) {
  // On the orbit, (7.3)'s error after a wrong start obeys dx[k] = M dx[k-1] with
  // M = [[c, 2a^2/(1+a^2)], [-2e/(1+a^2), e c + (1-e)(1+a^2)]], c = cos(2 theta)
  // (the last term from R[k]'s dependence on Vn in the push of (6.59)):
  // complex eigenvalues of modulus sqrt(det M).
  const Truth truth = rotational_map_run(orbit_start(0.0, 1.0, 1.0), 120);
  const PlantConstants constants = constants_of(chapter7_model());
  const WiperObserver observer(constants);
  const double e = constants.restitution, a2 = std::pow(std::tan(constants.theta_rad), 2);
  const double c = (1 - a2) / (1 + a2);
  const double det = c * (e * c + (1 - e) * (1 + a2)) + 4 * e * a2 / ((1 + a2) * (1 + a2));
  WiperEstimate estimate{truth.inputs[0].t_s, 0, truth.states[0].Vr + 0.02,
                         truth.states[0].Vn * 1.01, truth.states[0].R};
  std::vector<double> error;
  for (size_t k = 1; k < truth.inputs.size(); ++k) {
    estimate = observer.update(estimate, truth.inputs[k]);
    error.push_back(std::hypot(estimate.Vr - truth.states[k].Vr, estimate.Vn - truth.states[k].Vn));
  }
  const double rate = std::pow(error[100] / error[20], 1.0 / 80.0);
  std::printf("[measured] (7.3) alone: error contracts by %.4f per impact; sqrt(det M) = %.4f; "
              "error after 100 impacts %.2e\n", rate, std::sqrt(det), error[100]);
  EXPECT_NEAR(rate, std::sqrt(det), 0.01);
  EXPECT_GT(error[100], 1e-8);  // hence the start-up fit
}

TEST(WiperObserver, StartUpFitRefusesAnInconsistentWindow) {
  const Truth truth = rotational_map_run(orbit_start(0.1, 1.03, 0.97), 6);
  const WiperObserver observer(constants_of(chapter7_model()));
  std::vector<WiperImpactInput> window(truth.inputs.begin(), truth.inputs.begin() + 5);
  window[3].t_s += 0.02;  // one detection 20 ms late
  const WiperFit fit = observer.fit(window);
  std::printf("[measured] a window with one detection 20 ms late: residual %.2e s\n", fit.residual_s);
  EXPECT_GT(fit.residual_s, 1e-3);
}

TEST(WiperObserver, PeriodOneOrbitMatchesTheAnalyticFixedPoint) {
  // (6.55), (6.57), (6.58) coded in the controller against the analytic orbit.
  const analytic::WedgeModel model = chapter7_model();
  const double omega = 1.1 * kPi;
  for (double A_deg : {6.0, 9.0, 14.0}) {
    const analytic::SinusoidalOrbit orbit =
        analytic::sinusoidal_orbit(model, Actuation::kRotational, {1, 1}, deg_to_rad(A_deg), omega);
    const WiperPeriodOne p1 = wiper_period_one(constants_of(model), omega, deg_to_rad(A_deg));
    EXPECT_NEAR(p1.Vn, orbit.kinematics.Vn_right, 1e-12);
    EXPECT_NEAR(p1.R, orbit.kinematics.R, 1e-12);
    EXPECT_NEAR(p1.phase_rad, orbit.phase_right_rad, 1e-12);
    EXPECT_NEAR(p1.flight_s, orbit.kinematics.flight_right_s, 1e-12);
  }
  EXPECT_NEAR(wiper_minimum_amplitude_rad(constants_of(model)),
              analytic::minimum_amplitude(model, Actuation::kRotational, {1, 1}, omega), 1e-12);
}

}  // namespace
}  // namespace wiper::controllers

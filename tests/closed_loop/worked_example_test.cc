// The worked example of docs/controllers.md, compiled and run: a sinusoid
// phase-locked to the measured impacts. Keep the two in step.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analytic/plants.h"
#include "controllers/controller.h"
#include "closed_loop/closed_loop.h"

namespace example {

// --- docs/controllers.md, "A worked example" ---------------------------------
// A sinusoid with a phase-locked loop.
// Inputs:  measured impact times (ImpactEvent); the arm measurement's clock.
// Outputs: the paddle setpoint s = A sin(psi), psi_dot = omega, with its two
//          derivatives as feed-forward; continuous at every tick.
// Params:  amplitude_m A, omega_radps omega0, target_phase_rad phi*, gain k.
// At each impact the phase error psi(t_k) - phi* retunes the frequency,
// omega = omega0 - k (psi(t_k) - phi*), within +-10% of omega0: a late impact
// slows the paddle down until the impacts happen at phi* again.
class PhaseLockedSinusoid : public wiper::controllers::Controller {
 public:
  PhaseLockedSinusoid(double amplitude_m, double omega_radps, double target_phase_rad, double gain)
      : amplitude_(amplitude_m), omega0_(omega_radps), target_(target_phase_rad), gain_(gain) {}

  void reset(const wiper::PlantConstants& constants, double t0_s) override {
    constants_ = constants;
    t_ = t0_s;
    psi_ = 0.0;
    omega_ = omega0_;
  }

  void on_impact(const wiper::ImpactEvent& event) override {
    // The phase at the detection, extrapolated from the last tick.
    const double error = std::remainder(psi_ + omega_ * (event.t_s - t_) - target_, 2.0 * M_PI);
    omega_ = std::clamp(omega0_ - gain_ * error, 0.9 * omega0_, 1.1 * omega0_);
  }

  wiper::ArmCommand on_tick(const wiper::ArmMeasurement& arms) override {
    psi_ += omega_ * (arms.t_s - t_);
    t_ = arms.t_s;
    wiper::ArmCommand command;
    command.arms[0] = {amplitude_ * std::sin(psi_), amplitude_ * omega_ * std::cos(psi_),
                       -amplitude_ * omega_ * omega_ * std::sin(psi_)};
    return wiper::controllers::clamp_to_range(command, constants_);  // never beyond the arm's range
  }

 private:
  double amplitude_, omega0_, target_, gain_;
  wiper::PlantConstants constants_;
  double t_ = 0, psi_ = 0, omega_ = 0;
};
// -----------------------------------------------------------------------------

}  // namespace example

namespace wiper::closed_loop {
namespace {

// Thrown from the paddle 3% faster than the period-one orbit's v*, and out of
// phase (the first impact comes 0.3 rad early), the ball settles on Holmes'
// period-one orbit, with the impacts pulled onto the target phase phi*.
TEST(WorkedExample, LocksTheImpactsOntoTheTargetPhase) {
  const double g = 9.81, e = 0.5, omega = 20.0, gamma = 1.2;
  const double amplitude = gamma * g / (omega * omega);
  const double phase = std::acos(M_PI * (1 - e) / ((1 + e) * gamma));  // Holmes' phi*
  analytic::BallPlantConfig config;
  config.model = {g, e};
  config.ball_velocity_mps = 1.03 * M_PI * g / omega;
  config.ball_height_m = 0.0;
  analytic::BallPlant plant(config);
  example::PhaseLockedSinusoid controller(amplitude, omega, phase, 2.0);
  sensors::ImpactSensor ideal({}, 1);
  ClosedLoopOptions options;
  options.max_impacts = 150;
  const ClosedLoopResult result =
      run_closed_loop(plant, controller, ideal, plant.nominal_constants(), options);
  ASSERT_EQ(result.outcome, RunOutcome::kCompleted) << result.reason;
  ASSERT_EQ(result.true_impacts.size(), 150u);
  const auto& impacts = result.true_impacts;
  const TrueImpact& last = impacts.back();
  // From 3% and 0.3 rad off to the floor set by the 1 ms quadratic hold, whose
  // velocity error A omega^3 tick^2 / 2 = 1.2e-4 m/s jitters each impact.
  EXPECT_NEAR(last.t_s - impacts[impacts.size() - 2].t_s, 2 * M_PI / omega, 1e-4 * 2 * M_PI / omega);
  EXPECT_NEAR(last.normal_velocity_after + last.arm_velocity, M_PI * g / omega, 1e-3);
  // At the target phase the paddle is at A sin(phi*), moving at A omega cos(phi*).
  EXPECT_NEAR(last.arm_position, amplitude * std::sin(phase), 1e-3 * amplitude);
  EXPECT_NEAR(last.arm_velocity, amplitude * omega * std::cos(phase), 1e-3 * amplitude * omega);
}

}  // namespace
}  // namespace wiper::closed_loop

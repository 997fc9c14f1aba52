// The blind laws fed by hand: measured impact times and an ideal arm simulated
// here, the commands compared with the thesis's formulas written out again.
#include <gtest/gtest.h>

#include "ball_harness.h"

#include <cmath>
#include <memory>
#include <vector>

#include "controllers/ball_controller.h"
#include "controllers/registry.h"
#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::controllers {
namespace {

using test::Harness;
using test::ball_constants;
using test::ball_spec;
using test::fallback_impacts;
using test::kG;
using test::kTick;

// Two measured impacts 1 s apart: the command is (4.7) with t_u (4.5) and
// s_dot_u (4.6) from the observer (4.14), s_rho and v_rho of impact 3.
TEST(DeadbeatHandFed, SecondImpactInstallsTheQuadraticOf47) {
  const double e = 0.7, s_rho = 0.1, v_rho = 5.5;
  Harness h(ball_spec("deadbeat", {{"gamma_mps2", "gamma_dyn"}}, {{1, 0.0, 4.9, {}}, {3, s_rho, v_rho, {}}}),
            PlantKind::kBall, ball_constants(e));
  const double t1 = 1.0004, t2 = 2.0107;
  h.impact(t1);
  h.impact(t2);
  h.run_until(2.5);
  const ArmSample a1 = h.arm_at(t1), a2 = h.arm_at(t2);
  const double dt = t2 - t1;
  const double v_hat = e * kG / 2 * dt - e * (a2.position - a1.position) / dt + (1 + e) * a2.velocity;  // (4.14)
  const double root = std::sqrt(v_hat * v_hat - 2 * kG * (s_rho - a2.position));
  const double t_u = t2 + (v_hat + root) / kG;                  // (4.5)
  const double sdot_u = (v_rho - e * root) / (1 + e);           // (4.6)
  const double gamma = -e * e / ((1 + e) * (1 + e)) * kG;       // (4.21)
  const double t = h.now() - kTick, tau = t - t_u;              // the last command's tick
  const ArmSetpoint& command = h.last().arms[0];
  EXPECT_NEAR(command.position, s_rho + sdot_u * tau + gamma / 2 * tau * tau, 1e-9);  // (4.7)
  EXPECT_NEAR(command.velocity, sdot_u + gamma * tau, 1e-9);
  EXPECT_NEAR(command.acceleration, gamma, 1e-12);
  const auto& status = dynamic_cast<BallController&>(*h.controller).status();
  EXPECT_TRUE(status.tracking);
  EXPECT_EQ(status.impact_number, 2);
  EXPECT_NEAR(status.predicted_impact_s, t_u, 1e-12);
  EXPECT_NEAR(status.velocity_estimate, v_hat, 1e-12);
}

// The integral form: v_rho[k+1] solves (4.25) for the reference impact time
// t_rho[k+2] = t[1] + T(2) + T(3) + T(4), anchored at the first measured impact.
TEST(DeadbeatHandFed, IntegralFormAimsAtTheReferenceImpactTimes) {
  const double e = 0.7, flight = 1.05;
  Harness h(ball_spec("deadbeat_integral", {{"gamma_mps2", "0"}}, {{1, 0.0, 0.0, {flight}}}),
            PlantKind::kBall, ball_constants(e));
  const auto [t1, t2] = fallback_impacts(e, flight);
  h.impact(t1);
  h.impact(t2);
  h.run_until(t2 + 0.4);
  const ArmSample a1 = h.arm_at(t1), a2 = h.arm_at(t2);
  const double dt = t2 - t1;
  const double v_hat = e * kG / 2 * dt - e * (a2.position - a1.position) / dt + (1 + e) * a2.velocity;
  const double root = std::sqrt(v_hat * v_hat - 2 * kG * (0.0 - a2.position));
  const double t_u = t2 + (v_hat + root) / kG;
  const double t_rho = t1 + 3 * flight;  // impact 4 (impact 3 is at t_u, near t1 + 2 T)
  const double delta = t_rho - t_u;
  const double v_rho = 0.0 / delta + kG / 2 * delta;  // (4.25), s_rho = 0 throughout
  const ArmSetpoint& command = h.last().arms[0];
  const double sdot_u = command.velocity + 0.0 * (t_u - (h.now() - kTick));  // gamma = 0
  EXPECT_NEAR((1 + e) * sdot_u + e * root, v_rho, 1e-9);  // (4.6) solved for v_rho
  EXPECT_NEAR(command.acceleration, 0.0, 1e-12);
}

// (4.16): after two impacts the paddle mirrors the estimated ball with the
// gain -(1-e)/(1+e) - kappa1 (E_rho - E_hat).
TEST(MirrorHandFed, CommandMirrorsTheEstimatedBall) {
  const double e = 0.7, kappa1 = 0.025, v_rho = kG / 2;
  Harness h(ball_spec("blind_mirror", {}, {{1, 0.0, v_rho, {}}}), PlantKind::kBall, ball_constants(e));
  const auto [t1, t2] = fallback_impacts(e, 2 * v_rho / kG);
  h.impact(t1);
  h.impact(t2);
  h.run_until(t2 + 0.3);
  const ArmSample a1 = h.arm_at(t1), a2 = h.arm_at(t2);
  const double dt = t2 - t1;
  const double v_hat = e * kG / 2 * dt - e * (a2.position - a1.position) / dt + (1 + e) * a2.velocity;
  const double energy_hat = kG * a2.position + v_hat * v_hat / 2, energy_rho = v_rho * v_rho / 2;
  const double gain = -(1 - e) / (1 + e) - kappa1 * (energy_rho - energy_hat);
  const double tau = h.now() - kTick - t2;
  const double beta = a2.position + v_hat * tau - kG / 2 * tau * tau;
  const ArmSetpoint& command = h.last().arms[0];
  EXPECT_NEAR(command.position, gain * beta, 1e-9);
  EXPECT_NEAR(command.velocity, gain * (v_hat - kG * tau), 1e-9);
  EXPECT_NEAR(command.acceleration, -gain * kG, 1e-9);
  EXPECT_LT(command.position, beta);  // below the ball
}

// (6.62) with (6.58): each arm is at mu = 0 at its impact phase, moving into
// the wedge and decelerating; the left arm half a period after the right.
TEST(SinusoidalCommands, WiperArmsCrossTheirNominalAngleAtTheImpactPhases) {
  PlantConstants constants;  // Wiper, theta = 40 deg, e = 0.7
  const double omega = 1.1 * kPi, amplitude = deg_to_rad(9.0);
  Harness h(ball_spec("sinusoidal", {{"amplitude_deg", "9"}, {"omega_radps", "3.4557519189487724"}}, {}),
            PlantKind::kWiper, constants);
  const double e = constants.restitution, alpha = std::tan(constants.theta_rad);
  const double phi = std::acos((1 - e) / (1 + e) * 2 * alpha / (amplitude * kPi));  // (6.58)
  const double t_right = phi / omega, t_left = (phi + kPi) / omega;
  h.run_until(t_left + 0.01);
  for (const auto& [t, arm] : {std::pair{t_right, 0}, std::pair{t_left, 1}}) {
    const ArmSample sample = h.arm_at(t, arm);
    EXPECT_NEAR(sample.position, 0.0, 1e-6) << arm;  // the tick's quadratic of the sinusoid
    EXPECT_NEAR(sample.velocity, amplitude * omega * std::cos(phi), 1e-5) << arm;
  }
  // Below the physical minimum amplitude of (6.58) the orbit does not exist.
  ControllerRegistry registry;
  register_builtin_controllers(registry);
  auto tiny = registry.create(ball_spec("sinusoidal", {{"amplitude_deg", "1"}}, {}), PlantKind::kWiper);
  EXPECT_THROW(tiny->reset(constants, 0.0), ParameterError);
}

}  // namespace
}  // namespace wiper::controllers

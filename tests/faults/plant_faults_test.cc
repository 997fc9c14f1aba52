// Physical faults: motors too weak to follow their commands, and a puck that
// escapes. Each run ends with a clear status, lost with the plant's reason
// when the puck goes, and nothing in it is a controller fault or a crash.
#include <cmath>
#include <gtest/gtest.h>
#include <string>

#include "fault_harness.h"

namespace wiper::faults {
namespace {

// scenarios/wiper_period_one_physics.yaml, 12 s: the sinusoid juggles the
// puck in full physics, arms of 4 kg on servos of 20 N m.
std::string physics_juggling(double torque_limit_nm) {
  return std::string(R"(
plant: {kind: wiper, backend: physics, physics_mode: full, friction: 0.3, arm_mass_kg: 4,
        theta_deg: 40, incline_deg: 15, restitution: 0.7, arm_length_m: 1.2}
controller: {name: sinusoidal, parameters: {amplitude_deg: 9, omega_radps: 3.4557519189487724}}
initial: {throw: {position_m: [0, 0.9], velocity_mps: [-1.2, 0.2], time_s: 0.72}}
stop: {duration_s: 12}
motors: {torque_limit_nm: )")
      .append(std::to_string(torque_limit_nm))
      .append("}\n");
}

TEST(PlantFaults, SaturatedMotorsLoseThePuckWithAReason) {
  const auto nominal = run_loop(scenario_from(physics_juggling(20)));
  ASSERT_EQ(nominal.outcome, closed_loop::RunOutcome::kCompleted) << nominal.reason;
  ASSERT_GE(nominal.true_impacts.size(), 10u);
  // 0.2 N m cannot swing a 4 kg arm through 9 deg at 1.1 pi rad/s (it needs a few N m).
  const auto weak = run_loop(scenario_from(physics_juggling(0.2)));
  // Measured: the arms cannot even hold their line, the puck falls past a
  // pivot at t = 1.5 s before any impact.
  EXPECT_EQ(weak.outcome, closed_loop::RunOutcome::kLost) << weak.reason;
  EXPECT_NE(weak.reason.find("puck"), std::string::npos) << weak.reason;
  EXPECT_TRUE(std::isfinite(weak.end_time_s));
  // Saturation shows in the impacts: the arms meet the puck elsewhere, or not at all.
  bool differs = weak.true_impacts.size() != nominal.true_impacts.size();
  for (size_t i = 0; !differs && i < weak.true_impacts.size(); ++i)
    differs = std::abs(weak.true_impacts[i].arm_position - nominal.true_impacts[i].arm_position) > 1e-3;
  EXPECT_TRUE(differs);
}

// A throw far up the table at 6 m/s along the right arm leaves the workspace
// over its end, whichever model runs it.
TEST(PlantFaults, AnEscapingPuckIsLostWithTheReasonOnEveryBackend) {
  for (const std::string backend : {"exact-planar", "physics"}) {
    SCOPED_TRACE(backend);
    const auto s = scenario_from(std::string("plant: {kind: wiper, backend: ")
                                     .append(backend)
                                     .append(", theta_deg: 40, arm_length_m: 0.6}\n")
                                     .append("controller: {name: sinusoidal, parameters: {amplitude_deg: 9, omega_radps: 3.4557519189487724}}\n")
                                     .append("initial: {throw: {position_m: [0.1, 0.3], velocity_mps: [3, 6]}}\n")
                                     .append("stop: {duration_s: 10}\n"));
    const auto result = run_loop(s);
    EXPECT_EQ(result.outcome, closed_loop::RunOutcome::kLost) << result.reason;
    EXPECT_FALSE(result.reason.empty());
    EXPECT_LT(result.end_time_s, 5.0);
  }
}

// On the rotational map, a start 40 % off the orbit throws the puck beyond the arms.
TEST(PlantFaults, AMapOrbitStartedFarOffIsLostWithTheReason) {
  const auto s = scenario_from(R"(
plant: {kind: wiper, backend: map, theta_deg: 40, restitution: 0.5}
controller: {name: sinusoidal, parameters: {amplitude_deg: 12, omega_radps: 4.0734, m: 1}}
initial: {orbit: {n: 1, m: 1, perturbation: 0.4}}
stop: {impacts: 300}
)");
  const auto result = run_loop(s);
  EXPECT_EQ(result.outcome, closed_loop::RunOutcome::kLost) << result.reason;
  EXPECT_NE(result.reason.find("puck"), std::string::npos) << result.reason;
}

}  // namespace
}  // namespace wiper::faults

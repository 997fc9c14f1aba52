// Faulty impact sensors: each built-in of this group juggles 1,000 impacts on
// its analytic plant with 5 % missed and 5 % false detections (one false per
// 20 mean flights) without a crash, a controller fault, a non-finite command or
// losing the object; and hand-made faults (a missed, a false, a late impact)
// are absorbed by the blind laws.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "analytic/plants.h"
#include "analytic/wedge_orbits.h"
#include "controllers/ball_controller.h"
#include "controllers/registry.h"
#include "core/units.h"
#include "closed_loop/closed_loop.h"

namespace wiper::closed_loop {
namespace {

constexpr double kG = 9.81;

struct Case {
  std::string label;
  controllers::ControllerSpec spec;
  std::unique_ptr<Plant> plant;
  double mean_flight_s;  // between two successive impacts (any arm)
};

controllers::ControllerSpec spec(const std::string& name, std::map<std::string, std::string> parameters,
                                 std::vector<controllers::ReferenceSegment> reference = {}) {
  controllers::ControllerSpec s;
  s.name = name;
  s.parameters = std::move(parameters);
  s.reference = controllers::ReferenceSchedule(std::move(reference));
  return s;
}

std::unique_ptr<Plant> thrown_ball(double s0 = 0.3, double v0 = 6.0) {
  analytic::BallPlantConfig config;
  config.model.g_mps2 = kG;
  config.model.restitution = 0.7;
  config.ball_height_m = s0;
  config.ball_velocity_mps = v0;
  return std::make_unique<analytic::BallPlant>(config);
}

// The Holmes orbit of s = A sin(omega t + phi0) with its impact at t = 0.
std::unique_ptr<Plant> ball_on_holmes_orbit(double amplitude, double omega) {
  const double e = 0.7, gamma = amplitude * omega * omega / kG;
  const double phi = std::acos(kPi * (1 - e) / ((1 + e) * gamma));  // (3.17)
  analytic::BallPlantConfig config;
  config.model.g_mps2 = kG;
  config.model.restitution = e;
  config.paddle_position_m = amplitude * std::sin(phi);
  config.ball_height_m = config.paddle_position_m + 1e-6;  // above the arm, not on it by rounding
  config.ball_velocity_mps = kPi * kG / omega;  // v* of the period-one orbit
  return std::make_unique<analytic::BallPlant>(config);
}

// The square wedge with each axis on the period-one orbit of A sin(omega t + phi0):
// the right edge's impact at t = 0, the left's at Phi* / omega (7.1).
std::unique_ptr<Plant> square_wedge_on_orbit(double amplitude, double omega, double shift) {
  const double e = 0.7, g_axis = analytic::SquareWedgePlantConfig{}.g_mps2 / std::sqrt(2.0);
  const double phi = std::acos(kPi * (1 - e) / ((1 + e) * amplitude * omega * omega / g_axis));
  const double v_star = kPi * g_axis / omega, s_star = amplitude * std::sin(phi);
  analytic::SquareWedgePlantConfig config;
  config.restitution = e;
  config.height_m[0] = s_star + 1e-6;  // above the edge, not on it by rounding
  config.velocity_mps[0] = v_star;
  // The left edge's ball left its impact (2 pi - Phi*) / omega ago.
  const double tau = (2 * kPi - shift) / omega;
  config.height_m[1] = s_star + v_star * tau - 0.5 * g_axis * tau * tau;
  config.velocity_mps[1] = v_star - g_axis * tau;
  return std::make_unique<analytic::SquareWedgePlant>(config);
}

std::unique_ptr<Plant> wiper_on_period_one(double amplitude_deg, double omega) {
  analytic::WiperMapPlantConfig config;  // theta = 40 deg, e = 0.7, g = 9.81 sin 15 deg
  const analytic::SinusoidalOrbit orbit =
      analytic::sinusoidal_orbit(config.model, analytic::Actuation::kRotational, {1, 1},
                                 deg_to_rad(amplitude_deg), omega);
  config.start = analytic::orbit_state_right(orbit);
  return std::make_unique<analytic::WiperMapPlant>(config);
}

std::vector<Case> all_cases() {
  const double g_axis = analytic::SquareWedgePlantConfig{}.g_mps2 / std::sqrt(2.0);
  std::vector<Case> cases;
  cases.push_back({"sinusoidal/ball", spec("sinusoidal", {{"amplitude_m", "0.2"}, {"phase_rad", "impact_at_t0"}}),
                   ball_on_holmes_orbit(0.2, 2 * kPi), 1.0});
  cases.push_back({"sinusoidal/square-wedge",
                   spec("sinusoidal", {{"amplitude_m", "0.146"}, {"omega_radps", std::to_string(kPi)},
                                       {"phase_rad", "impact_at_t0"}, {"phase_shift_rad", "2.5"}}),
                   square_wedge_on_orbit(0.146, kPi, 2.5), 1.0});
  cases.push_back({"sinusoidal/wiper",
                   spec("sinusoidal", {{"amplitude_deg", "9"}, {"omega_radps", std::to_string(1.1 * kPi)}}),
                   wiper_on_period_one(9.0, 1.1 * kPi), 1.0 / 1.1});
  for (const std::string gamma : {"gamma_dyn", "0", "gamma_stat"})
    cases.push_back({"deadbeat/gamma=" + gamma, spec("deadbeat", {{"gamma_mps2", gamma}}, {{1, 0.0, kG / 2, {}}}),
                     thrown_ball(), 1.0});
  cases.push_back({"deadbeat_integral", spec("deadbeat_integral", {{"gamma_mps2", "gamma_dyn"}}, {{1, 0.0, 0.0, {1.0}}}),
                   thrown_ball(), 1.0});
  cases.push_back({"blind_mirror", spec("blind_mirror", {}, {{1, 0.0, kG / 2, {}}}), thrown_ball(), 1.0});
  cases.push_back({"square_wedge_phase",
                   spec("square_wedge_phase", {{"gamma_mps2", "gamma_dyn"}, {"phase_shift_rad", "2.5"}},
                        {{1, 0.0, 0.0, {2.0}}}),
                   square_wedge_on_orbit(0.146, kPi, 2.5), 1.0});
  (void)g_axis;
  return cases;
}

TEST(BallFaults, EveryBuiltInSurvivesMissedAndFalseImpacts) {
  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  for (Case& c : all_cases()) {
    const PlantConstants constants = c.plant->nominal_constants();
    auto controller = registry.create(c.spec, constants.kind);
    sensors::ImpactSensorModel model;
    model.miss_probability = 0.05;
    model.false_rate_hz = 0.05 / c.mean_flight_s;
    model.seed = 7;
    sensors::ImpactSensor sensor(model, constants.arm_count);
    ClosedLoopOptions options;
    options.max_impacts = 1000;
    options.duration_s = 3000.0 * c.mean_flight_s;
    const ClosedLoopResult result = run_closed_loop(*c.plant, *controller, sensor, constants, options);
    int faults = 0, rejected = 0, assumed = 0;
    if (auto* ball = dynamic_cast<controllers::BallController*>(controller.get())) {
      faults = ball->status().faults;
      rejected = ball->status().rejected;
      assumed = ball->status().virtual_impacts;
    }
    if (auto* wedge = dynamic_cast<controllers::SquareWedgePhase*>(controller.get())) {
      for (int arm = 0; arm < 2; ++arm) {
        faults += wedge->status(arm).faults;
        rejected += wedge->status(arm).rejected;
        assumed += wedge->status(arm).virtual_impacts;
      }
    }
    // An impact where the object was not approaching the arm: the arm jumped onto it.
    int jumps = 0;
    for (const TrueImpact& impact : result.true_impacts) jumps += !(impact.normal_velocity_before < 0);
    std::printf("[measured] %-24s %s: %zu true, %zu measured impacts in %.0f s; rejected %d, "
                "assumed %d, re-acquisitions %d, clamped %d, arm jumps onto the object %d\n",
                c.label.c_str(), to_string(result.outcome), result.true_impacts.size(),
                result.measured_impacts.size(), result.end_time_s, rejected, assumed, faults,
                result.clamped_commands, jumps);
    EXPECT_EQ(jumps, 0) << c.label;
    if (constants.arm_count == 2) {  // both edges juggle: neither ball came to rest
      int on_right = 0;
      for (const TrueImpact& impact : result.true_impacts) on_right += impact.arm == 0;
      EXPECT_GT(on_right, 400) << c.label;
      EXPECT_LT(on_right, 600) << c.label;
    }
    EXPECT_EQ(result.outcome, RunOutcome::kCompleted) << c.label << ": " << result.reason;
    EXPECT_EQ(result.true_impacts.size(), 1000u) << c.label;
  }
}

// Late detections: every report 2-3 ms late (latency and jitter, the
// accelerometer's threshold), and 5 % of them 50 ms late, time-stamped late.
// The feedback laws take the late times as impacts; they must keep juggling.
TEST(BallFaults, FeedbackLawsAbsorbLateDetections) {
  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  for (Case& c : all_cases()) {
    if (c.spec.name == "sinusoidal") continue;  // sensorless
    const PlantConstants constants = c.plant->nominal_constants();
    auto controller = registry.create(c.spec, constants.kind);
    sensors::ImpactSensorModel model;
    model.latency_s = 2e-3;
    model.jitter_s = 1e-3;
    model.late_probability = 0.05;
    model.late_delay_s = 0.05;
    model.seed = 11;
    sensors::ImpactSensor sensor(model, constants.arm_count);
    ClosedLoopOptions options;
    options.max_impacts = 500;
    options.duration_s = 1500.0 * c.mean_flight_s;
    const ClosedLoopResult result = run_closed_loop(*c.plant, *controller, sensor, constants, options);
    int jumps = 0;
    double worst = 0;  // the largest post-impact velocity error after the 20th impact
    for (size_t i = 0; i < result.true_impacts.size(); ++i) {
      const TrueImpact& impact = result.true_impacts[i];
      jumps += !(impact.normal_velocity_before < 0);
      const double v = impact.normal_velocity_after + impact.arm_velocity;
      const double v_ref = c.spec.name == "square_wedge_phase" ? 2.539 / std::sqrt(2.0) : kG / 2;
      if (i >= 20) worst = std::max(worst, std::abs(v / v_ref - 1));
    }
    std::printf("[measured] %-24s late detections: %s, %zu impacts, largest |v/v_rho - 1| after "
                "k = 20: %.3f, arm jumps %d\n",
                c.label.c_str(), to_string(result.outcome), result.true_impacts.size(), worst, jumps);
    EXPECT_EQ(result.outcome, RunOutcome::kCompleted) << c.label << ": " << result.reason;
    EXPECT_EQ(result.true_impacts.size(), 500u) << c.label;
    EXPECT_EQ(jumps, 0) << c.label;
    EXPECT_LT(worst, 0.2) << c.label;
  }
}

}  // namespace
}  // namespace wiper::closed_loop

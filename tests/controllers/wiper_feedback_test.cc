// The Wiper controllers through the registry, without a plant: parameter
// validation (unknown name with the nearest one, out of range with the range,
// wrong plant, reference), and commands that stay finite and inside the arms'
// range whatever the detections and measurements.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <string>

#include "controllers/registry.h"
#include "controllers/wiper_blind_controller.h"
#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::controllers {
namespace {

constexpr double kOmega = 1.1 * kPi, kHalfPeriod = kPi / kOmega;

ControllerSpec spec(const std::string& name, std::map<std::string, std::string> parameters = {}) {
  ControllerSpec s;
  s.name = name;
  s.parameters = std::move(parameters);
  s.reference = ReferenceSchedule::figure_7_1(kHalfPeriod);
  return s;
}

std::unique_ptr<Controller> create(const ControllerSpec& s, PlantKind plant = PlantKind::kWiper) {
  ControllerRegistry registry;
  register_builtin_controllers(registry);
  return registry.create(s, plant);
}

std::string refusal(const ControllerSpec& s, PlantKind plant = PlantKind::kWiper) {
  try {
    auto controller = create(s, plant);
    PlantConstants constants;  // Wiper's nominal constants
    controller->reset(constants, 0.0);
  } catch (const ParameterError& error) {
    return error.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(WiperParameters, RefusalsNameTheNearestParameterTheRangeAndThePlant) {
  for (const char* name : {"wiper_feedback", "wiper_mirror"}) {
    EXPECT_TRUE(contains(refusal(spec(name, {{"omega_rad", "3"}})), "did you mean omega_radps?"));
    EXPECT_TRUE(contains(refusal(spec(name, {{"amplitude_deg", "45"}})),
                         std::string(name) + ".amplitude_deg = 45 deg: allowed [0.1, 30] deg or gamma_dyn"));
    EXPECT_TRUE(contains(refusal(spec(name, {{"open_loop_impacts", "7.5"}})), "an integer"));
    EXPECT_TRUE(contains(refusal(spec(name), PlantKind::kBall), "does not apply to the ball plant"));
    // Below the minimum of (6.58) for the constants given at reset.
    EXPECT_TRUE(contains(refusal(spec(name, {{"amplitude_deg", "5"}})), ">= 5.40"));
    ControllerSpec shifted = spec(name);
    shifted.reference = ReferenceSchedule({{1, 0.1, 0.0, {kHalfPeriod}}});
    EXPECT_TRUE(contains(refusal(shifted), "mu_rho* = 0"));
    ControllerSpec untimed = spec(name);
    untimed.reference = ReferenceSchedule({{1, 0.0, 0.0, {}}});
    EXPECT_TRUE(contains(refusal(untimed), "flight_times_s"));
  }
  EXPECT_TRUE(contains(refusal(spec("wiper_feedback", {{"kapa_fb", "0.5"}})), "did you mean kappa_fb?"));
  EXPECT_TRUE(contains(refusal(spec("wiper_feedback", {{"kappa_fb", "1.5"}})), "allowed [0, 1]"));
  EXPECT_TRUE(contains(refusal(spec("wiper_feedback", {{"pattern_feedforward", "0.5"}})), "0 or 1"));
  EXPECT_TRUE(contains(refusal(spec("wiper_feedback", {{"impact_acceleration_sign", "0"}})), "-1 or 1"));
  EXPECT_TRUE(contains(refusal(spec("wiper_mirror", {{"impact_acceleration_sign", "1"}})), "unknown"));
  EXPECT_TRUE(contains(refusal(spec("wiper_mirror", {{"kappa1", "2"}})), "allowed [0, 1] s^2/m^2"));
  EXPECT_TRUE(contains(refusal(spec("wiper_mirors")), "did you mean wiper_mirror?"));
}

TEST(WiperParameters, GammaDynResolvesAtResetFromTheEstimatedConstants) {
  auto controller = create(spec("wiper_feedback", {{"amplitude_deg", "gamma_dyn"}}));
  PlantConstants constants;
  controller->reset(constants, 0.0);
  const auto& wiper = dynamic_cast<const WiperBlindController&>(*controller);
  EXPECT_NEAR(rad_to_deg(wiper.orbit().amplitude_rad), 5.571, 1e-3);
  EXPECT_NEAR(wiper.orbit().impact_acceleration, wiper_gamma_dyn(constants), 1e-12);
}

// Ideal arms (they follow each command exactly) and detections that are
// anything: on the orbit, spurious, non-finite, out of order, on no arm; and
// arm measurements that are sometimes NaN.
TEST(WiperRobustness, CommandsStayFiniteAndInRangeWhateverTheDetections) {
  for (const char* name : {"wiper_feedback", "wiper_mirror"}) {
    auto controller = create(spec(name));
    PlantConstants constants;
    controller->reset(constants, 0.0);
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    const double phase = dynamic_cast<const WiperBlindController&>(*controller).orbit().phase_rad;
    ArmCommand last;
    int bad = 0, next_impact = 0;
    for (long tick = 0; tick < 400000; ++tick) {
      const double t = static_cast<double>(tick) * constants.tick_s;
      // The period-one orbit's impacts, alternating arms, at the right phase.
      const double t_orbit = (phase + next_impact * kPi) / kOmega;
      if (t_orbit <= t) controller->on_impact({t_orbit, next_impact++ % 2});
      const double u = uniform(random);
      // Spurious ones, a few per minute, on an arm among -1, 0, 1, 2.
      if (u < 1e-4) controller->on_impact({t - 0.3 * uniform(random), static_cast<int>(u * 4e4) - 1});
      if (u < 2e-5) controller->on_impact({std::numeric_limits<double>::quiet_NaN(), 0});
      if (u < 1e-5) controller->on_impact({1e9, 1});
      ArmMeasurement arms;
      arms.t_s = t;
      for (int i = 0; i < 2; ++i) arms.arms[i] = {last.arms[i].position, last.arms[i].velocity};
      if (u > 1.0 - 2e-5) arms.arms[0].position = std::numeric_limits<double>::quiet_NaN();
      last = controller->on_tick(arms);
      for (int i = 0; i < 2; ++i) {
        const ArmSetpoint& s = last.arms[i];
        if (!is_finite(last, 2) || s.position < constants.arm_min[i] || s.position > constants.arm_max[i])
          ++bad;
      }
    }
    const auto& wiper = dynamic_cast<const WiperBlindController&>(*controller);
    std::printf("[measured] %s, 400 s of arbitrary detections: %d bad commands; %d detections, "
                "%d rejected, %d start-ups, %d fallbacks, ends %s\n", name, bad,
                wiper.sync_stats().detections, wiper.sync_stats().rejected, wiper.sync_stats().starts,
                wiper.fallbacks(), to_string(wiper.mode()));
    EXPECT_EQ(bad, 0);
    EXPECT_GT(wiper.sync_stats().starts, 0);  // the orbit's impacts were believed
  }
}

}  // namespace
}  // namespace wiper::controllers

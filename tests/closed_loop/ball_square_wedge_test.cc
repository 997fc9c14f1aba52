// The square wedge (Section 7.2): two decoupled balls, one per edge, each under
// g / sqrt(2). square_wedge_phase holds any phase shift Phi* between them (7.1);
// the sinusoid (7.1) sets it open loop.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "analytic/plants.h"
#include "controllers/ball_controller.h"
#include "controllers/registry.h"
#include "core/units.h"
#include "closed_loop/closed_loop.h"

namespace wiper::closed_loop {
namespace {

struct AxisImpacts {
  std::vector<double> t[2], s[2], v[2];
};

AxisImpacts split(const ClosedLoopResult& result) {
  AxisImpacts axes;
  for (const TrueImpact& impact : result.true_impacts) {
    axes.t[impact.arm].push_back(impact.t_s);
    axes.s[impact.arm].push_back(impact.arm_position);
    axes.v[impact.arm].push_back(impact.normal_velocity_after + impact.arm_velocity);
  }
  return axes;
}

// The measured phase shift of the left edge's impact k after the right's,
// 2 pi (t_y - t_x) / P, wrapped to [0, 2 pi).
double phase_shift(const AxisImpacts& axes, size_t k, double period) {
  const double lag = std::fmod(axes.t[1][k] - axes.t[0][k], period);
  return 2.0 * kPi * (lag < 0 ? lag + period : lag) / period;
}

std::string exact(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

ClosedLoopResult run_wedge(const controllers::ControllerSpec& spec, const analytic::SquareWedgePlantConfig& config,
                           int impacts, int* faults = nullptr) {
  analytic::SquareWedgePlant plant(config);
  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  auto controller = registry.create(spec, PlantKind::kSquareWedge);
  sensors::ImpactSensor sensor({}, 2);
  ClosedLoopOptions options;
  options.max_impacts = impacts;
  options.duration_s = 10.0 * impacts;
  const ClosedLoopResult result = run_closed_loop(plant, *controller, sensor, plant.nominal_constants(), options);
  if (faults) {
    auto& wedge = dynamic_cast<controllers::SquareWedgePhase&>(*controller);
    *faults = wedge.status(0).faults + wedge.status(1).faults;
  }
  return result;
}

// A period-two orbit (Phi* = 0.7 pi: successive flights 0.7 s and 1.3 s) from
// two balls dropped out of phase: reached and held, the measured phase shift
// converging to Phi*, each axis on its reference flight P = 2 s.
TEST(SquareWedgePhase, ReachesAndHoldsAPeriodTwoOrbitAtThePhaseShift) {
  const double period = 2.0, g_axis = analytic::SquareWedgePlantConfig{}.g_mps2 / std::sqrt(2.0);
  for (const double shift : {0.7 * kPi, kPi, 1.4 * kPi}) {
    controllers::ControllerSpec spec;
    spec.name = "square_wedge_phase";
    spec.parameters = {{"phase_shift_rad", exact(shift)}, {"gamma_mps2", "gamma_dyn"}};
    spec.reference = controllers::ReferenceSchedule({{1, 0.0, 0.0, {period}}});
    analytic::SquareWedgePlantConfig config;
    config.height_m[0] = 0.2;
    config.height_m[1] = 0.45;
    int faults = 0;
    const ClosedLoopResult result = run_wedge(spec, config, 80, &faults);
    ASSERT_EQ(result.outcome, RunOutcome::kCompleted) << result.reason;
    const AxisImpacts axes = split(result);
    ASSERT_GE(axes.t[0].size(), 38u);
    ASSERT_GE(axes.t[1].size(), 38u);
    const size_t n = std::min(axes.t[0].size(), axes.t[1].size());
    double worst_phase = 0, worst_flight = 0, worst_velocity = 0;
    for (size_t k = 10; k < n; ++k) {
      worst_phase = std::max(worst_phase, std::abs(phase_shift(axes, k, period) - shift));
      for (int arm = 0; arm < 2; ++arm) {
        worst_flight = std::max(worst_flight, std::abs(axes.t[arm][k] - axes.t[arm][k - 1] - period));
        worst_velocity = std::max(worst_velocity, std::abs(axes.v[arm][k] - g_axis * period / 2));
      }
    }
    std::printf("[measured] Phi* = %.3f rad: phase at k = 1, 3, 10: %.3f %.3f %.3f; from k = 10 the "
                "largest phase error %.2g rad, flight error %.2g s, velocity error %.2g m/s\n",
                shift, phase_shift(axes, 0, period), phase_shift(axes, 2, period),
                phase_shift(axes, 9, period), worst_phase, worst_flight, worst_velocity);
    EXPECT_GT(std::abs(phase_shift(axes, 0, period) - shift), 0.1) << "the start was not out of phase";
    EXPECT_LT(worst_phase, 1e-6);
    EXPECT_LT(worst_flight, 1e-6);
    EXPECT_LT(worst_velocity, 1e-6);
    EXPECT_EQ(faults, 0);
  }
}

// Open loop, (7.1) with the sinusoid: on each axis's stable Holmes orbit the
// left edge's impacts lag the right's by Phi* / omega. Start: each ball 10 %
// too fast and the left one 0.3 rad out of phase; both lock onto the sinusoids.
TEST(SinusoidalSquareWedge, ImpactsKeepThePhaseShiftOf71) {
  const double omega = kPi, amplitude = 0.146, shift = 2.5, period = 2.0 * kPi / omega, e = 0.7;
  controllers::ControllerSpec spec;
  spec.name = "sinusoidal";
  spec.parameters = {{"amplitude_m", exact(amplitude)}, {"omega_radps", exact(omega)},
                     {"phase_shift_rad", exact(shift)}, {"phase_rad", "impact_at_t0"}};
  analytic::SquareWedgePlantConfig config;
  const double g_axis = config.g_mps2 / std::sqrt(2.0);
  const double holmes = std::acos(kPi * (1 - e) / ((1 + e) * amplitude * omega * omega / g_axis));  // (3.17)
  const double v_star = kPi * g_axis / omega, s_star = amplitude * std::sin(holmes);
  config.height_m[0] = s_star + 1e-6;  // above the edge, not on it by rounding
  config.velocity_mps[0] = 1.1 * v_star;
  const double tau = (2 * kPi - (shift - 0.3)) / omega;  // since the left ball's last impact
  config.height_m[1] = s_star + 1.1 * v_star * tau - 0.5 * g_axis * tau * tau;
  config.velocity_mps[1] = 1.1 * v_star - g_axis * tau;
  const ClosedLoopResult result = run_wedge(spec, config, 120);
  ASSERT_EQ(result.outcome, RunOutcome::kCompleted) << result.reason;
  const AxisImpacts axes = split(result);
  const size_t n = std::min(axes.t[0].size(), axes.t[1].size());
  ASSERT_GE(n, 55u);
  const auto impact_phase = [&](int arm, size_t k) {  // the sinusoid's phase at the impact
    return std::remainder(omega * axes.t[arm][k] + holmes - (arm == 1 ? shift : 0.0), 2.0 * kPi);
  };
  std::printf("[measured] sinusoid on the square wedge: shift %.4f rad at k = 1, %.6f at k = %zu "
              "(Phi* = %.3f); impact phases %.6f, %.6f (Holmes %.6f)\n",
              phase_shift(axes, 0, period), phase_shift(axes, n - 1, period), n, shift,
              impact_phase(0, n - 1), impact_phase(1, n - 1), holmes);
  EXPECT_GT(std::abs(phase_shift(axes, 0, period) - shift), 0.1);
  EXPECT_NEAR(phase_shift(axes, n - 1, period), shift, 1e-4);
  EXPECT_NEAR(impact_phase(0, n - 1), holmes, 1e-4);
  EXPECT_NEAR(impact_phase(1, n - 1), holmes, 1e-4);
}

}  // namespace
}  // namespace wiper::closed_loop

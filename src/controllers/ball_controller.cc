#include "controllers/ball_controller.h"

#include <cmath>
#include <string>

#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::controllers {

namespace {

void require_ball_constants(const PlantConstants& constants) {
  require_positive("constants.g_mps2", constants.g_mps2, "m/s^2");
  require_in_range("constants.restitution", constants.restitution, 0.0, 1.0, Bound::kClosed,
                   Bound::kOpen);
}

AxisConstants axis_constants(const PlantConstants& constants, int arm, double g) {
  return {g, constants.restitution, constants.arm_min[arm], constants.arm_max[arm]};
}

}  // namespace

BallController::BallController(BallAxisSettings settings, ReferenceSchedule schedule)
    : clock_(schedule), axis_(std::move(settings), std::move(schedule), &clock_) {}

void BallController::reset(const PlantConstants& constants, double t0_s) {
  require_ball_constants(constants);
  constants_ = constants;
  clock_.clear();
  axis_.reset(axis_constants(constants, 0, constants.g_mps2), t0_s);
}

void BallController::on_impact(const ImpactEvent& event) {
  if (event.arm == 0) axis_.queue_impact(event.t_s);
}

ArmCommand BallController::on_tick(const ArmMeasurement& arms) {
  ArmCommand command;
  command.arms[0] = axis_.on_tick(arms.t_s, arms.arms[0]);
  command = clamp_to_range(command, constants_);
  axis_.sent(command.arms[0]);
  return command;
}

SquareWedgePhase::SquareWedgePhase(BallAxisSettings settings, ReferenceSchedule schedule,
                                   double phase_shift_rad)
    : clock_(schedule),
      axes_{BallAxis(settings, schedule, &clock_),
            BallAxis([&] {
                       BallAxisSettings lagging = settings;
                       lagging.phase_fraction = phase_shift_rad / (2.0 * kPi);  // (7.1)
                       return lagging;
                     }(),
                     schedule, &clock_)} {}

void SquareWedgePhase::reset(const PlantConstants& constants, double t0_s) {
  require_ball_constants(constants);
  constants_ = constants;
  clock_.clear();
  // Section 5.2: along each edge's normal the puck feels g cos(45 deg) = g / sqrt(2).
  const double g_axis = constants.g_mps2 / std::sqrt(2.0);
  for (int arm = 0; arm < 2; ++arm) axes_[arm].reset(axis_constants(constants, arm, g_axis), t0_s);
}

void SquareWedgePhase::on_impact(const ImpactEvent& event) {
  if (event.arm == 0 || event.arm == 1) axes_[event.arm].queue_impact(event.t_s);
}

ArmCommand SquareWedgePhase::on_tick(const ArmMeasurement& arms) {
  ArmCommand command;
  for (int arm = 0; arm < 2; ++arm) command.arms[arm] = axes_[arm].on_tick(arms.t_s, arms.arms[arm]);
  command = clamp_to_range(command, constants_);
  for (int arm = 0; arm < 2; ++arm) axes_[arm].sent(command.arms[arm]);
  return command;
}

ParameterSpec gamma_parameter() {
  return {"gamma_mps2", "m/s^2", 0.0, -100.0, 100.0,
          "the arm's acceleration gamma at impact, (4.7); gamma_stat (4.20) or gamma_dyn (4.21) "
          "are resolved from the estimated e",
          {"gamma_stat", "gamma_dyn"}};
}

ParameterSpec noise_level_parameter() {
  return {"noise_level", "", 0.0, 0.0, 1.0,
          "eps_nl of (4.24): the observer's v_hat is multiplied by 1 + nu eps_nl, nu uniform in [-1, 1]"};
}

ParameterSpec noise_seed_parameter() {
  return {"noise_seed", "", 1.0, 0.0, 9007199254740992.0, "seed of the observer noise (an integer)"};
}

ParameterSpec window_parameter() {
  return {"window", "", 0.4, 0.05, 0.49,
          "an impact is accepted within this fraction of the predicted flight from the predicted "
          "time; with none by then, it is assumed to have happened as planned"};
}

BallAxisSettings ball_settings(const std::string& controller, const ParameterValues& values,
                               BallLaw law, bool has_gamma) {
  BallAxisSettings settings;
  settings.law = law;
  if (has_gamma) {
    settings.gamma_symbol = values.symbol("gamma_mps2");
    settings.gamma_mps2 = values.number("gamma_mps2");
  }
  settings.noise_level = values.number("noise_level");
  const double seed = values.number("noise_seed");
  if (seed != std::floor(seed))
    throw ParameterError(controller + ".noise_seed", format_number(seed), "an integer");
  settings.noise_seed = static_cast<std::uint64_t>(seed);
  settings.window = values.number("window");
  return settings;
}

void require_positive_velocity(const ReferenceSchedule& schedule) {
  for (size_t i = 0; i < schedule.segments().size(); ++i) {
    const double v = schedule.segments()[i].velocity_ref;
    if (!(v > 0))
      throw ParameterError("reference[" + std::to_string(i) + "].velocity_ref",
                           format_number(v) + " m/s", "> 0 m/s",
                           "the ball must leave the paddle after each impact");
  }
}

}  // namespace wiper::controllers

// BallPlant (plants.h): the 1D ball on a commanded paddle. Between two ticks
// both the ball (3.4) and the paddle (the command's quadratic) are quadratics
// in time, so their gap is one too and the impact instant is its first root,
// found in closed form: exact to rounding, with no sampling step to miss a graze.

#include <cmath>
#include <limits>

#include "analytic/plants.h"
#include "core/parameter_error.h"

namespace wiper::analytic {

namespace {

double position_at(const ArmSetpoint& s, double tau) {
  return s.position + s.velocity * tau + 0.5 * s.acceleration * tau * tau;
}
double velocity_at(const ArmSetpoint& s, double tau) { return s.velocity + s.acceleration * tau; }

// The first tau in (0, horizon] where c0 + c1 tau + c2 tau^2 falls through zero
// (a root where the gap decreases), or NaN. c0 >= 0 is the gap at tau = 0.
double first_closing_root(double c0, double c1, double c2, double horizon) {
  const double none = std::numeric_limits<double>::quiet_NaN();
  double roots[2] = {none, none};
  if (c2 == 0.0) {
    if (c1 != 0.0) roots[0] = -c0 / c1;
  } else {
    const double discriminant = c1 * c1 - 4.0 * c2 * c0;
    if (discriminant < 0.0) return none;
    // The stable pair of formulas: no cancellation between c1 and the root.
    const double q = -0.5 * (c1 + std::copysign(std::sqrt(discriminant), c1));
    roots[0] = q / c2;
    roots[1] = q != 0.0 ? c0 / q : none;
  }
  double best = none;
  for (double tau : roots) {
    if (!(tau > 0.0) || tau > horizon) continue;
    if (!(c1 + 2.0 * c2 * tau < 0.0)) continue;  // touching or opening: not an impact
    if (std::isnan(best) || tau < best) best = tau;
  }
  return best;
}

}  // namespace

BallPlant::BallPlant(const BallPlantConfig& config)
    : config_(config),
      t_(config.t0_s),
      paddle_{config.paddle_position_m, 0.0, 0.0},
      origin_{config.t0_s, config.ball_height_m, config.ball_velocity_mps} {
  config_.model.validate();
  require_in_range("ball_height_m", config.ball_height_m, config.paddle_position_m,
                   std::numeric_limits<double>::infinity(), Bound::kClosed, Bound::kOpen, "m");
  require_in_range("paddle_position_m", config.paddle_position_m, config.paddle_min_m,
                   config.paddle_max_m, Bound::kClosed, Bound::kClosed, "m");
}

PlantConstants BallPlant::nominal_constants() const {
  PlantConstants constants;
  constants.kind = PlantKind::kBall;
  constants.arm_count = 1;
  constants.g_mps2 = config_.model.g_mps2;
  constants.restitution = config_.model.restitution;
  constants.theta_rad = 0.0;
  constants.arm_min = {config_.paddle_min_m, config_.paddle_min_m};
  constants.arm_max = {config_.paddle_max_m, config_.paddle_max_m};
  return constants;
}

ArmMeasurement BallPlant::measure_arms() const {
  ArmMeasurement measurement;
  measurement.t_s = t_;
  measurement.arm_count = 1;
  measurement.arms[0] = {paddle_.position, paddle_.velocity};
  return measurement;
}

PlantSnapshot BallPlant::snapshot() const {
  PlantSnapshot snapshot;
  snapshot.t_s = t_;
  snapshot.arm_count = 1;
  snapshot.arm_position = {paddle_.position, std::nan("")};
  const double tau = t_ - origin_.t_s, g = config_.model.g_mps2;
  snapshot.y_m = origin_.s_m + origin_.v_mps * tau - 0.5 * g * tau * tau;
  snapshot.vy_mps = origin_.v_mps - g * tau;
  return snapshot;
}

PlantStatus BallPlant::advance(double t_end_s, const ArmCommand& command,
                               std::vector<TrueImpact>& impacts) {
  return advance_recording(t_end_s, command, impacts, records_);
}

PlantStatus BallPlant::advance_recording(double t_end_s, const ArmCommand& command,
                                         std::vector<TrueImpact>& impacts, std::vector<ImpactRecord>& records) {
  if (!lost_reason_.empty()) return PlantStatus::kLost;
  const double g = config_.model.g_mps2, e = config_.model.restitution;
  const ArmSetpoint paddle = command.arms[0];  // anchored at t_
  const auto finish = [&](PlantStatus status) {
    const double tau = t_end_s - t_;
    paddle_ = {position_at(paddle, tau), velocity_at(paddle, tau), paddle.acceleration};
    // A resting ball rides the paddle: its flight origin moves with it.
    if (resting_) origin_ = {t_end_s, paddle_.position, paddle_.velocity};
    t_ = t_end_s;
    return status;
  };
  // A resting ball takes off when the paddle falls away faster than gravity
  // (the command's acceleration holds for the whole tick).
  if (resting_) {
    if (!(paddle.acceleration < -g)) return finish(PlantStatus::kRunning);
    resting_ = false;
    origin_ = {t_, position_at(paddle, 0.0), velocity_at(paddle, 0.0)};
  }
  double t = t_;
  for (int impacts_this_tick = 0;; ++impacts_this_tick) {
    const double tau_ball = t - origin_.t_s, tau_paddle = t - t_;
    const double ball = origin_.s_m + origin_.v_mps * tau_ball - 0.5 * g * tau_ball * tau_ball;
    const double ball_rate = origin_.v_mps - g * tau_ball;
    const double gap = ball - position_at(paddle, tau_paddle);
    const double closing = ball_rate - velocity_at(paddle, tau_paddle);
    // Holmes' map flies the ball back to the height it left (2 v / g) whatever
    // the paddle does; the exact model meets the paddle where it is. Both treat
    // the first fall, from a throw, exactly.
    const bool map_flight = config_.dynamics == BallDynamicsKind::kMap && origin_.t_s > config_.t0_s;
    double tau = std::numeric_limits<double>::quiet_NaN();
    if (map_flight) {
      const double t_impact = origin_.t_s + 2.0 * origin_.v_mps / g;
      if (t_impact > t && t_impact <= t_end_s) tau = t_impact - t;
    } else if (gap < 0.0 && closing < 0.0) {
      tau = 0.0;  // the new command put the paddle above the ball: it strikes it now
    } else {
      // A gap a rounding below zero while the two separate is no impact.
      tau = first_closing_root(std::max(gap, 0.0), closing, -0.5 * (g + paddle.acceleration), t_end_s - t);
    }
    if (std::isnan(tau)) break;
    const double t_impact = t + tau;
    const double tb = t_impact - origin_.t_s, tp = t_impact - t_;
    const double v_before = origin_.v_mps - g * tb;
    const double s = position_at(paddle, tp), s_dot = velocity_at(paddle, tp);
    const double v_after = (1.0 + e) * s_dot - e * v_before;  // (3.5)
    impacts.push_back({t_impact, 0, s, v_before - s_dot, v_after - s_dot, s, s_dot});
    // The exact ball meets the paddle where it is: the impact's place is the paddle's height.
    if (config_.dynamics == BallDynamicsKind::kExact)
      records.push_back(impact_record(impacts.back(), {0.0, s}, {0.0, v_before}, {0.0, v_after}));
    origin_ = {t_impact, s, v_after};
    if (config_.dynamics == BallDynamicsKind::kMap && !(v_after > 0.0)) {
      // Holmes' map flies the ball 2 v / g: a ball leaving downward has no flight.
      lost_reason_ = "the ball leaves the paddle downward (v = " + std::to_string(v_after) +
                     " m/s): outside the small-amplitude map's domain";
      return finish(PlantStatus::kLost);
    }
    // A ball that leaves slower than kRestSpeed would bounce ever faster
    // (the chatter of an inelastic ball, infinitely many impacts in finite
    // time): it comes to rest on the paddle, and rides it until released.
    constexpr double kRestSpeed = 1e-6;
    constexpr int kChatterImpacts = 1000;
    if ((!(v_after - s_dot > kRestSpeed) || impacts_this_tick >= kChatterImpacts) &&
        !(paddle.acceleration < -g)) {
      resting_ = true;
      return finish(PlantStatus::kRunning);
    }
    t = t_impact;
  }
  return finish(PlantStatus::kRunning);
}

}  // namespace wiper::analytic

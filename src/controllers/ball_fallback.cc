#include "controllers/ball_fallback.h"

#include <algorithm>
#include <cmath>

namespace wiper::controllers {

namespace {
constexpr double kQuietFlights = 2.0;  // no impact for this many flights: toss
constexpr double kUpAcceleration = 2.0, kDownAcceleration = -3.0;  // in g
constexpr double kLaunchFraction = 0.5;  // of the reference velocity g T / 2 (3.8)
}  // namespace

void BallFallback::start(double e, double g, double flight_s, double center_m, double t_s,
                         double arm_position_m) {
  e_ = e;
  g_ = g;
  flight_s_ = flight_s;
  sinusoid_ = HolmesSinusoid::period_one(e, g, flight_s, center_m, t_s);
  const double trough = sinusoid_.at(t_s).position;
  if (std::isfinite(arm_position_m) && arm_position_m < trough) {
    center_m -= trough - arm_position_m;
    sinusoid_.center_m = center_m;
  }
  center_m_ = center_m;
  last_event_s_ = t_s;
  tossing_ = false;
}

void BallFallback::start_toss(double t_s) {
  const ArmSetpoint now = sinusoid_.at(t_s);
  const double launch = kLaunchFraction * g_ * flight_s_ / 2.0;
  const double up = kUpAcceleration * g_, down = kDownAcceleration * g_;
  const double v0 = std::min(now.velocity, launch);
  up_ = {t_s, now.position, v0, up};
  switch_s_ = t_s + (launch - v0) / up;
  const ArmSetpoint release = up_.at(switch_s_);
  down_ = {switch_s_, release.position, release.velocity, down};
  end_s_ = switch_s_ + release.velocity / -down;
  tossing_ = true;
  ++tosses_;
}

ArmSetpoint BallFallback::at(double t_s) {
  if (tossing_ && t_s >= end_s_) {  // the toss is over: the sinusoid again, from its trough
    tossing_ = false;
    sinusoid_ = HolmesSinusoid::period_one(e_, g_, flight_s_, center_m_, t_s);
    last_event_s_ = t_s;
  }
  if (!tossing_ && t_s - last_event_s_ > kQuietFlights * flight_s_) start_toss(t_s);
  if (!tossing_) return sinusoid_.at(t_s);
  return t_s < switch_s_ ? up_.at(t_s) : down_.at(t_s);
}

}  // namespace wiper::controllers

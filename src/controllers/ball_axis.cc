#include "controllers/ball_axis.h"

#include <algorithm>
#include <cmath>

namespace wiper::controllers {

namespace {

constexpr double kGuardMargin_m = 1e-3;   // a new plan must lie this far below the cautious ball
constexpr int kFaultCount = 3;            // rejections or virtual impacts in a row
constexpr double kMinFlightFraction = 0.05;  // shorter flights are chatter or double reports
constexpr double kMinApproachFraction = 0.1; // slowest approach planned, fraction of v_rho
constexpr double kAssumedTolerance = 0.3;    // an assumed impact's velocity, relative error allowed
constexpr double kCautiousFraction = 0.25;   // of the estimated separation speed, for the guard

}  // namespace

BallAxis::BallAxis(BallAxisSettings settings, ReferenceSchedule schedule, ReferenceClock* clock)
    : settings_(std::move(settings)), schedule_(std::move(schedule)), clock_(clock) {}

void BallAxis::reset(const AxisConstants& constants, double t0_s) {
  k_ = constants;
  const double e = k_.restitution, g = k_.g_mps2;
  if (settings_.gamma_symbol == "gamma_stat")
    gamma_ = gamma_stat(e, g);  // (4.20)
  else if (settings_.gamma_symbol == "gamma_dyn")
    gamma_ = gamma_dyn(e, g);   // (4.21)
  else
    gamma_ = settings_.gamma_mps2;
  trace_.clear();
  noise_.reset(settings_.noise_level, settings_.noise_seed);
  queued_.clear();
  last_acceleration_ = 0;
  status_ = {};
  status_.gamma_mps2 = gamma_;
  have_last_ = false;
  tracking_ = false;
  enter_fallback(t0_s);
}

void BallAxis::queue_impact(double t_s) {
  if (std::isfinite(t_s))
    queued_.push_back(t_s);
  else
    ++status_.rejected;
}

ArmSetpoint BallAxis::on_tick(double t_s, const ArmSample& measured) {
  trace_.record(t_s, measured, last_acceleration_);
  std::sort(queued_.begin(), queued_.end());
  for (double t_event : queued_) handle(t_event, t_s);
  queued_.clear();
  if (tracking_ && t_s > plan_.t_u + plan_.window_s) virtual_impact(t_s);
  return command(t_s);
}

double BallAxis::reference_flight(int slot) const {
  double flight = 0;
  if (settings_.law == BallLaw::kDeadbeatIntegral && clock_)
    flight = clock_->flight(slot);
  else
    flight = 2.0 * schedule_.at(slot).velocity_ref / k_.g_mps2;  // (3.8)
  return std::isfinite(flight) && flight > 0 ? flight : 1.0;
}

int BallAxis::next_slot(double t_s) {
  if (settings_.law != BallLaw::kDeadbeatIntegral || !clock_) return status_.impact_number + 1;
  if (!clock_->anchored()) {
    clock_->anchor(t_s, settings_.phase_fraction);  // the first measured impact
    return 1;
  }
  return clock_->nearest_slot(t_s, settings_.phase_fraction, status_.impact_number + 1);
}

void BallAxis::handle(double t_event, double t_now) {
  ArmSample arm;
  if (!trace_.at(t_event, arm)) {  // older than the trace: cannot be used
    ++status_.rejected;
    return;
  }
  const BallImpact impact{t_event, arm.position, arm.velocity};
  fallback_.impact_measured(t_now);
  if (tracking_)
    track(impact, t_now);
  else
    acquire(impact, t_now);
}

void BallAxis::acquire(const BallImpact& impact, double t_now) {
  const int slot = next_slot(impact.t_s);
  const double min_flight = kMinFlightFraction * reference_flight(slot);
  const bool consistent =
      have_last_ && consistent_flight(last_, impact, k_.g_mps2, min_flight);
  status_.impact_number = slot;
  ++status_.accepted;
  if (!consistent) {  // the first of a pair, or a pair no flight links: start again from it
    last_ = impact;
    have_last_ = true;
    return;
  }
  const double v_hat =
      observe_velocity(last_, impact, k_.restitution, k_.g_mps2) * noise_.factor();  // (4.14), (4.24)
  start_tracking(impact, v_hat, t_now);
}

void BallAxis::start_tracking(const BallImpact& impact, double v_hat, double t_now) {
  Plan plan;
  const bool planned = make_plan(impact, v_hat, plan);
  last_ = impact;
  have_last_ = true;
  if (!planned) return;  // keep acquiring from this impact
  status_.velocity_estimate = v_hat;
  install(plan, impact, v_hat, t_now);
  have_prior_ = false;
  last_measured_ = true;
  tracking_ = true;
  status_.tracking = true;
  rejections_in_row_ = 0;
  virtual_in_row_ = 0;
}

void BallAxis::reject(double t_now) {
  ++status_.rejected;
  if (++rejections_in_row_ >= kFaultCount) {
    ++status_.faults;
    have_last_ = false;
    enter_fallback(t_now);
  }
}

bool BallAxis::supersedes(const BallImpact& impact) const {
  if (!have_prior_ || !last_measured_ || impact.t_s <= last_.t_s) return false;
  const double offset = std::abs(impact.t_s - prior_plan_.t_u);
  const double min_flight = kMinFlightFraction * (prior_plan_.t_u - prior_.t_s);
  return offset <= prior_plan_.window_s && offset < 0.5 * std::abs(last_.t_s - prior_plan_.t_u) &&
         consistent_flight(prior_, impact, k_.g_mps2, min_flight);
}

// After an assumed impact, the flight from it to a measured one must start
// with about the velocity assumed (3.4); otherwise the assumption was wrong (the
// ball did not bounce as planned) and the impact is rejected.
bool BallAxis::confirms_assumed(const BallImpact& impact) const {
  const double dt = impact.t_s - last_.t_s;
  const double implied = (impact.s_m - last_.s_m) / dt + k_.g_mps2 / 2.0 * dt;
  return std::abs(implied - assumed_velocity_) <= kAssumedTolerance * std::abs(assumed_velocity_);
}

void BallAxis::track(const BallImpact& impact, double t_now) {
  const bool superseding = supersedes(impact);
  const BallImpact& from = superseding ? prior_ : last_;
  const Plan& predicted = superseding ? prior_plan_ : plan_;
  const double min_flight = kMinFlightFraction * (predicted.t_u - from.t_s);
  if (!superseding && (std::abs(impact.t_s - plan_.t_u) > plan_.window_s ||
                       !consistent_flight(last_, impact, k_.g_mps2, min_flight) ||
                       (!last_measured_ && !confirms_assumed(impact)))) {
    reject(t_now);
    return;
  }
  const double v_hat =
      observe_velocity(from, impact, k_.restitution, k_.g_mps2) * noise_.factor();  // (4.14), (4.24)
  const int slot = predicted.slot;
  if (superseding) {
    ++status_.superseded;
  } else {
    prior_ = last_;
    prior_plan_ = plan_;
    have_prior_ = true;
  }
  last_measured_ = true;
  status_.impact_number = slot;
  status_.velocity_estimate = v_hat;
  ++status_.accepted;
  rejections_in_row_ = 0;
  virtual_in_row_ = 0;
  Plan plan;
  last_ = impact;
  have_last_ = true;
  if (!make_plan(impact, v_hat, plan)) {  // no plan reaches the reference: re-acquire
    ++status_.faults;
    enter_fallback(t_now);
    return;
  }
  install(plan, impact, v_hat, t_now);
}

void BallAxis::virtual_impact(double t_now) {
  ArmSample arm;
  if (!trace_.at(plan_.t_u, arm)) {
    const ArmSetpoint planned = plan_.path.at(plan_.t_u);
    arm = {planned.position, planned.velocity};
  }
  const BallImpact impact{plan_.t_u, arm.position, arm.velocity};
  const double v_after = plan_.v_after;
  ++status_.virtual_impacts;
  status_.impact_number = plan_.slot;
  status_.velocity_estimate = v_after;
  prior_ = last_;
  prior_plan_ = plan_;
  have_prior_ = true;
  last_measured_ = false;
  assumed_velocity_ = v_after;
  last_ = impact;
  have_last_ = true;
  Plan plan;
  if (++virtual_in_row_ >= kFaultCount || !make_plan(impact, v_after, plan)) {
    ++status_.faults;
    have_last_ = false;
    enter_fallback(t_now);
    return;
  }
  install(plan, impact, v_after, t_now);
}

void BallAxis::enter_fallback(double t_now) {
  const int slot = status_.impact_number + 1;
  const double center =
      std::clamp(schedule_.at(slot).position_ref, k_.arm_min, k_.arm_max);
  ArmSample arm;
  const double position = trace_.latest(arm) ? arm.position : center;
  fallback_.start(k_.restitution, k_.g_mps2, reference_flight(slot), center, t_now, position);
  tracking_ = false;
  status_.tracking = false;
  pending_ = false;
}

bool BallAxis::make_plan(const BallImpact& impact, double v_hat, Plan& plan) const {
  if (!std::isfinite(v_hat)) return false;
  const bool ok = settings_.law == BallLaw::kBlindMirror ? plan_mirror(impact, v_hat, plan)
                                                         : plan_deadbeat(impact, v_hat, plan);
  if (!ok) return false;
  plan.window_s = settings_.window * (plan.t_u - impact.t_s);
  const ArmSetpoint at_impact = plan.path.at(plan.t_u);
  return std::isfinite(at_impact.position) && std::isfinite(at_impact.velocity) &&
         std::isfinite(plan.v_after) && plan.t_u > impact.t_s;
}

bool BallAxis::plan_deadbeat(const BallImpact& impact, double v_hat, Plan& plan) const {
  const double g = k_.g_mps2, e = k_.restitution;
  const bool integral = settings_.law == BallLaw::kDeadbeatIntegral && clock_;
  int slot = status_.impact_number + 1;
  const double v_nominal =
      integral ? g * clock_->flight(slot + 1) / 2.0 : schedule_.at(slot).velocity_ref;
  const double q_min = kMinApproachFraction * std::abs(v_nominal);
  // (4.4): aim at s_rho[k+1]; where the ball cannot reach it with an approach
  // speed of at least q_min (or it lies outside the arm's range), aim lower.
  double s_target = std::min(schedule_.at(slot).position_ref, k_.arm_max);
  double disc = v_hat * v_hat - 2.0 * g * (s_target - impact.s_m);
  if (disc < q_min * q_min) {
    s_target = impact.s_m + (v_hat * v_hat - q_min * q_min) / (2.0 * g);
    disc = q_min * q_min;
  }
  if (s_target < k_.arm_min) {
    s_target = k_.arm_min;
    disc = v_hat * v_hat - 2.0 * g * (s_target - impact.s_m);
  }
  if (!(disc > 0)) return false;
  const double q = std::sqrt(disc);                  // |v^-[k+1]|
  const double t_u = impact.t_s + (v_hat + q) / g;   // (4.5)
  double v_rho = schedule_.at(slot).velocity_ref;
  if (integral) {
    // Stay in phase: a slot already more than half a flight past is skipped.
    for (int guard = 0; guard < 100; ++guard) {
      if (t_u - clock_->time(slot, settings_.phase_fraction) <= 0.5 * clock_->flight(slot + 1)) break;
      ++slot;
    }
    const double flight = clock_->flight(slot + 1);
    const double delta = std::clamp(clock_->time(slot + 1, settings_.phase_fraction) - t_u,
                                    0.5 * flight, 1.5 * flight);  // saturated phase error
    const double s_next = schedule_.at(slot + 1).position_ref;
    v_rho = (s_next - s_target) / delta + g / 2.0 * delta;  // (4.25)
  }
  const double sdot_u = (v_rho - e * q) / (1.0 + e);  // (4.6)
  plan.path = {t_u, s_target, sdot_u, gamma_};        // (4.7)
  plan.t_u = t_u;
  plan.v_after = v_rho;
  plan.slot = slot;
  return true;
}

bool BallAxis::plan_mirror(const BallImpact& impact, double v_hat, Plan& plan) const {
  const double g = k_.g_mps2, e = k_.restitution;
  const int slot = status_.impact_number + 1;
  const ReferenceSegment& reference = schedule_.at(slot);
  const double s_rho = reference.position_ref;
  const double energy_rho = g * s_rho + 0.5 * reference.velocity_ref * reference.velocity_ref;
  const double energy_hat = g * impact.s_m + 0.5 * v_hat * v_hat;  // E_hat[k] (4.16)
  const double gain = std::clamp(-(1.0 - e) / (1.0 + e) - settings_.kappa1 * (energy_rho - energy_hat),
                                 -1.0, 0.0);  // (4.16); bounded: the arm never follows the ball down
  const double height = impact.s_m - s_rho;
  const double disc = v_hat * v_hat + 2.0 * g * height;
  if (!(disc > 0) || (v_hat <= 0 && height <= 0)) return false;
  const double q = std::sqrt(disc);  // the ball's speed when beta_hat = s_rho
  plan.t_u = impact.t_s + (v_hat + q) / g;
  // s - s_rho = gain (beta_hat - s_rho), beta_hat = s[k] + v_hat (t - t[k]) - g/2 (t - t[k])^2.
  plan.path = {impact.t_s, s_rho + gain * height, gain * v_hat, -gain * g};
  plan.v_after = q * (e - gain * (1.0 + e));  // (3.5) with the arm at -gain q
  plan.slot = slot;
  return true;
}

void BallAxis::install(const Plan& plan, const BallImpact& impact, double v_hat, double t_now) {
  // What the arm follows until now stays available to the guard.
  if (!tracking_) {
    previous_is_fallback_ = true;
  } else if (!pending_) {
    previous_is_fallback_ = false;
    previous_ = plan_.path;
  }
  plan_ = plan;
  status_.predicted_impact_s = plan.t_u;
  const double g = k_.g_mps2, separation = std::max(0.0, v_hat - impact.sdot_mps);
  ball_ = {impact.t_s, impact.s_m, v_hat, -g};                                 // beta_hat (3.4)
  cautious_ = {impact.t_s, impact.s_m, impact.sdot_mps + kCautiousFraction * separation, -g};
  safe_ = {impact.t_s, impact.s_m, impact.sdot_mps, -g};
  const ArmSetpoint ball = ball_.at(t_now), path = plan.path.at(t_now);
  pending_ = cautious_.at(t_now).position - path.position < kGuardMargin_m;
  if (!pending_) return;
  // The gap to beta_hat is a quadratic in time: past its maximum the plan may
  // be taken as soon as it is below beta_hat; never later than half-way.
  const double a2 = 0.5 * (ball.acceleration - path.acceleration);
  const double a1 = ball.velocity - path.velocity;
  const double half_way = 0.5 * (t_now + plan.t_u);
  pending_deadline_s_ = (a2 < 0 && a1 > 0) ? std::min(t_now - a1 / (2.0 * a2), half_way) : half_way;
}

ArmSetpoint BallAxis::command(double t_s) {
  status_.tosses = fallback_.tosses();
  if (!tracking_) return fallback_.at(t_s);
  const ArmSetpoint path = plan_.path.at(t_s);
  if (!pending_) return path;
  // Take the plan once it is below the ball by a margin, the ball estimated
  // with a quarter of its estimated separation speed (robust to v_hat 4 times too large).
  const double below_cautious = cautious_.at(t_s).position - path.position;
  const double below_estimate = ball_.at(t_s).position - path.position;
  if (below_cautious >= kGuardMargin_m ||
      (t_s >= pending_deadline_s_ && below_estimate >= kGuardMargin_m)) {
    pending_ = false;
    return path;
  }
  // Meanwhile the lower of the previous trajectory and the arm's own free fall
  // from the impact, which the ball (it left faster than the arm) never meets.
  const ArmSetpoint previous = previous_is_fallback_ ? fallback_.at(t_s) : previous_.at(t_s);
  const ArmSetpoint safe = safe_.at(t_s);
  return previous.position < safe.position ? previous : safe;
}

}  // namespace wiper::controllers

#include "controllers/ball_observer.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"

namespace wiper::controllers {

double gamma_stat(double e, double g) { return -(1.0 + e * e) / ((1.0 + e) * (1.0 + e)) * g; }

double gamma_dyn(double e, double g) { return -(e * e) / ((1.0 + e) * (1.0 + e)) * g; }

double observe_velocity(const BallImpact& previous, const BallImpact& current, double e,
                        double g) {
  const double dt = current.t_s - previous.t_s;
  return e * g / 2.0 * dt - e * (current.s_m - previous.s_m) / dt +
         (1.0 + e) * current.sdot_mps;  // (4.14)
}

bool consistent_flight(const BallImpact& previous, const BallImpact& current, double g,
                       double min_flight_s) {
  const double dt = current.t_s - previous.t_s;
  if (!(dt >= min_flight_s) || !std::isfinite(dt)) return false;
  // (3.4) solved for the velocity that links the two impacts.
  const double v_previous = (current.s_m - previous.s_m) / dt + g / 2.0 * dt;
  const double v_before = v_previous - g * dt;
  return v_previous > previous.sdot_mps && v_before < current.sdot_mps;
}

ArmSetpoint Quadratic::at(double t_s) const {
  const double tau = t_s - t0_s;
  return {position + velocity * tau + 0.5 * acceleration * tau * tau, velocity + acceleration * tau,
          acceleration};
}

void ArmTrace::record(double t_s, const ArmSample& sample, double acceleration_before) {
  samples_.push_back({t_s, sample, acceleration_before});
  if (samples_.size() > kCapacity) samples_.pop_front();
}

bool ArmTrace::at(double t_s, ArmSample& sample) const {
  if (samples_.empty() || !std::isfinite(t_s) || t_s > samples_.back().t_s) return false;
  // The first sample at or after t_s ends the interval that contains it.
  const auto end = std::lower_bound(samples_.begin(), samples_.end(), t_s,
                                    [](const Entry& entry, double t) { return entry.t_s < t; });
  if (end == samples_.begin() && end->t_s > t_s) return false;  // older than the trace
  const double back = end->t_s - t_s, a = end->acceleration_before;
  sample.position = end->sample.position - end->sample.velocity * back + 0.5 * a * back * back;
  sample.velocity = end->sample.velocity - a * back;
  return true;
}

bool ArmTrace::latest(ArmSample& sample) const {
  if (samples_.empty()) return false;
  sample = samples_.back().sample;
  return true;
}

void ObserverNoise::reset(double level, std::uint64_t seed) {
  level_ = level;
  random_.seed(seed);
}

double ObserverNoise::factor() {
  if (level_ <= 0.0) return 1.0;
  const double u = static_cast<double>(random_() >> 11) * 0x1.0p-53;
  const double nu = 2.0 * u - 1.0;  // uniform in [-1, 1)
  return 1.0 + nu * level_;         // (4.24)
}

HolmesSinusoid HolmesSinusoid::period_one(double e, double g, double flight_s, double center_m,
                                          double t_start_s) {
  HolmesSinusoid s;
  s.center_m = center_m;
  s.t_start_s = t_start_s;
  s.omega_radps = 2.0 * kPi / flight_s;  // n = 1: v* = pi g / omega, flight 2 v*/g (3.8)
  const double c = kPi * (1.0 - e) / (1.0 + e);            // Gamma cos(phi*)  (3.17)
  const double d = (1.0 + e * e) / ((1.0 + e) * (1.0 + e));  // Gamma sin(phi*) = -gamma_stat / g
  s.phase_rad = std::atan2(d, c);
  s.amplitude_m = std::hypot(c, d) * g / (s.omega_radps * s.omega_radps);
  return s;
}

ArmSetpoint HolmesSinusoid::at(double t_s) const {
  const double phase = omega_radps * (t_s - t_start_s) - kPi / 2.0;
  const double w = omega_radps;
  return {center_m + amplitude_m * (std::sin(phase) - std::sin(phase_rad)),
          amplitude_m * w * std::cos(phase), -amplitude_m * w * w * std::sin(phase)};
}

ReferenceClock::ReferenceClock(ReferenceSchedule schedule) : schedule_(std::move(schedule)) {}

double ReferenceClock::flight(int slot) const {
  const double t = schedule_.empty() ? NAN : schedule_.flight_time_s(std::max(slot, 2));
  return std::isfinite(t) && t > 0 ? t : 1.0;
}

double ReferenceClock::offset(int slot) const {
  slot = std::max(slot, 1);
  while (static_cast<int>(cumulative_.size()) <= slot)
    cumulative_.push_back(cumulative_.back() + flight(static_cast<int>(cumulative_.size())));
  return cumulative_[slot];
}

void ReferenceClock::anchor(double t_s, double fraction) {
  anchor_s_ = t_s - fraction * flight(2);
  anchored_ = true;
}

double ReferenceClock::time(int slot, double fraction) const {
  return anchor_s_ + offset(slot) + fraction * flight(std::max(slot, 1) + 1);
}

int ReferenceClock::nearest_slot(double t_s, double fraction, int min_slot) const {
  int slot = std::max(min_slot, 1);
  // Reference times increase with the slot: walk forward while the next is nearer.
  for (int guard = 0; guard < 1000000; ++guard) {
    if (std::abs(time(slot + 1, fraction) - t_s) >= std::abs(time(slot, fraction) - t_s)) break;
    ++slot;
  }
  return slot;
}

}  // namespace wiper::controllers

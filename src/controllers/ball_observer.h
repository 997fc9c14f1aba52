#pragma once
// The pieces a blind ball controller builds its internal model from: what the
// robot measures (impact times, its own arm's motion) turned into an estimate
// of the ball, with the thesis's formulas. Nothing here sees the ball itself.
//
//   ArmTrace          the arm's measured position and rate at recent ticks; it
//                     gives s[k], s_dot[k] at a measured impact time t[k]
//   observe_velocity  the deadbeat velocity observer (4.14)
//   ObserverNoise     the multiplicative observer noise (4.24)
//   gamma_stat/dyn    the robust impact accelerations (4.20), (4.21)
//   HolmesSinusoid    the open-loop period-one sinusoid (3.7), (3.17), (3.19),
//                     used as the blind controllers' fallback
//   ReferenceClock    reference impact times t_rho[j] from a schedule's flight
//                     times, anchored at a measured impact (4.25), (7.1)

#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "controllers/reference.h"
#include "core/control_types.h"

namespace wiper::controllers {

// (4.20): the impact acceleration that puts the zero of (4.19) at z = +1 (zero
// static gain from Delta e to v; theory notes, misprint 3). e is the ESTIMATE.
double gamma_stat(double e, double g);
// (4.21): the impact acceleration that puts the zero of (4.19) at z = 0.
double gamma_dyn(double e, double g);

// An impact as the controller knows it: the measured time and its own arm's
// position and rate then (s[k], s_dot[k] of Section 4.2.5).
struct BallImpact {
  double t_s = 0;
  double s_m = 0;
  double sdot_mps = 0;
};

// (4.14): v_hat[k] = e g/2 (t[k]-t[k-1]) - e (s[k]-s[k-1])/(t[k]-t[k-1]) + (1+e) s_dot[k].
double observe_velocity(const BallImpact& previous, const BallImpact& current, double e, double g);

// True when a ballistic flight from `previous` to `current` is possible: the
// ball left the arm at t[k-1] ((3.4): v[k-1] > s_dot[k-1]) and came back onto
// it at t[k] (v^-[k] < s_dot[k]), after a flight of at least `min_flight_s`.
bool consistent_flight(const BallImpact& previous, const BallImpact& current, double g,
                       double min_flight_s);

// A quadratic in time: position + velocity (t - t0) + acceleration (t - t0)^2 / 2.
struct Quadratic {
  double t0_s = 0;
  double position = 0;
  double velocity = 0;
  double acceleration = 0;
  ArmSetpoint at(double t_s) const;
};

// The arm's measured motion at the last ticks. A measurement at tick t[j+1] is
// the end of the quadratic the arm followed since t[j] with the acceleration
// commanded at t[j]; a time inside (t[j], t[j+1]] is read back from it, which
// is exact for an arm that follows its commands and second order otherwise.
class ArmTrace {
 public:
  void clear() { samples_.clear(); }
  // `acceleration_before` is the acceleration commanded for the interval that
  // ends at t_s.
  void record(double t_s, const ArmSample& sample, double acceleration_before);
  // The arm at t_s; false when t_s is older than the trace or in its future.
  bool at(double t_s, ArmSample& sample) const;
  // The last measured sample; false when the trace is empty.
  bool latest(ArmSample& sample) const;

 private:
  struct Entry {
    double t_s;
    ArmSample sample;
    double acceleration_before;
  };
  static constexpr size_t kCapacity = 4096;
  std::deque<Entry> samples_;
};

// (4.24): the observer's estimate multiplied by 1 + nu eps_nl, nu uniform in
// [-1, 1] from a seeded generator (53 random bits, the same on every platform).
class ObserverNoise {
 public:
  void reset(double level, std::uint64_t seed);
  double factor();

 private:
  double level_ = 0;
  std::mt19937_64 random_;
};

// The open-loop sinusoid s(t) = center + A (sin(omega (t - t_start) - pi/2) - sin phi*)
// (3.7) on its period-one orbit with flight time T = 2 pi / omega (n = 1): it
// starts at its trough at t_start (a jump down is always safe for a ball above),
// and impacts at s = center, at the phase phi*, with the impact acceleration
// -A omega^2 sin phi* = gamma_stat, the middle of the stable range (3.19); then
// Gamma = A omega^2 / g = sqrt(c^2 + ((1+e^2)/(1+e)^2)^2), c = pi (1-e)/(1+e)
// (3.17), inside the stable window.
struct HolmesSinusoid {
  double center_m = 0, amplitude_m = 0, omega_radps = 0, phase_rad = 0, t_start_s = 0;
  static HolmesSinusoid period_one(double e, double g, double flight_s, double center_m,
                                   double t_start_s);
  ArmSetpoint at(double t_s) const;
};

// Reference impact times of a schedule's flight_times_s (4.25)-(4.26):
//   t_rho[1] = anchor,  t_rho[j] = anchor + sum_{i=2..j} T(i),
// with T(i) = schedule.flight_time_s(i). An axis may lag the anchor's axis by a
// fraction f of the next flight (the square wedge's phase shift (7.1):
// f = Phi* / (2 pi)): t_rho_f[j] = t_rho[j] + f T(j+1).
class ReferenceClock {
 public:
  explicit ReferenceClock(ReferenceSchedule schedule = {});
  bool anchored() const { return anchored_; }
  void clear() { anchored_ = false; }
  // Anchors so that slot 1 of the axis with lag fraction f is at t_s.
  void anchor(double t_s, double fraction);
  double time(int slot, double fraction) const;
  double flight(int slot) const;  // T(slot), the flight that ends at slot
  // The slot >= min_slot whose time is nearest t_s.
  int nearest_slot(double t_s, double fraction, int min_slot) const;

 private:
  ReferenceSchedule schedule_;
  bool anchored_ = false;
  double anchor_s_ = 0;
  mutable std::vector<double> cumulative_{0.0, 0.0};  // [j] = sum_{i=2..j} T(i)
  double offset(int slot) const;
};

}  // namespace wiper::controllers

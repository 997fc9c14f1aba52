// wiper_feedback: Chapter 7's rhythmic feedback control of Wiper in blindness,
// the sinusoid (6.62) modulated in phase and amplitude from the impact times.
//
//   inputs      measured impacts (time, arm); the arms' measured mu, mu_dot
//   outputs     both arms' setpoints (intrinsic angle [rad], rate, acceleration)
//   parameters  kappa_fb, the feedback gain of (7.8), in [0, 1]
//               pattern_feedforward (0 | 1): 0 keeps S_dot*, R* at their
//                 period-one values as the thesis does; 1 replaces the
//                 (1 - kappa_fb) term's rate by the reference pattern's own
//                 steady rate (see below)
//               impact_acceleration_sign (-1 | 1): -1 is (7.8), the arm
//                 decelerating at the impact; 1 puts -phi* in its place, the
//                 same position and rate at t_u but the acceleration
//                 +A f omega^2 sin(phi*): the accelerating branch that the
//                 thesis's conclusion says never held the puck in the lab.
//                 Only the closed loop takes it; the start-up and the
//                 fallback stay on the stable open-loop sinusoid (6.62)
//               and the common ones of wiper_blind_controller.h:
//               amplitude_deg [deg] or gamma_dyn, omega_radps [rad/s],
//               open_loop_impacts, sync_tolerance_s [s], max_coasted
//   reference   flight_times_s per segment, anchored at the measured impact
//               where the loop closes: t_rho[k0] = t[k0],
//               t_rho[j] = t_rho[j-1] + flight_time_s(j); position_ref = 0
//   equations   observer (7.3) (wiper_observer.h); the next impact time t_u
//               (7.4); the edge speed S_dot_u (7.5) for the post-impact
//               reference |Vn|_rho (7.6); the impact radius R_u (7.7); the
//               actuation (7.8), whose rate at t_u is (7.9); S_dot*, R*, phi*
//               from (6.55), (6.57), (6.58) with m = 1 (wiper_period_one.h)
//
// The arm to be hit next (impact k+1) follows (7.8):
//   mu(t) = A f (sin(omega (t - t_u[k+1]) + phi*) - sin(phi*)),
//   f = kappa (S_dot_u/S_dot*)(R*/R_u) + (1 - kappa),
// which is 0 at t_u with rate f mu_dot* = kappa mu_dot_u + (1 - kappa) mu_dot*,
// mu_dot_u = alpha S_dot_u/R_u. In intrinsic coordinates both arms use the same
// law (the thesis's sign(.) of (7.8) is its global convention). The arm just
// hit keeps its f and is re-anchored one reference flight after t_u, where its
// own next impact is due: in steady state both anchors are continuous.
// f is clamped to [0, 3]: the arm never retreats at an impact.
//
// With pattern_feedforward = 1 the rate at t_u is kappa mu_dot_u + (1 - kappa)
// mu_dot_rho, mu_dot_rho = alpha S_dot_rho/R_rho from the pattern's steady
// state around impact k+1: |Vn|_rho from (7.6) for impacts k and k+1 ((6.48),
// (6.49)), S_dot_rho from (6.24), R_rho = (1 + alpha^2) g T1 T2/(4 alpha^2)
// ((6.51)) for the flights T1, T2 on either side of impact k+1.

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "controllers/builtins.h"
#include "controllers/wiper_blind_controller.h"
#include "core/parameter_error.h"

namespace wiper::controllers {

namespace {

constexpr double kMaxFactor = 3.0;

// Reference impact times t_rho[j], anchored at a measured impact.
class ReferenceTimes {
 public:
  explicit ReferenceTimes(const ReferenceSchedule* schedule) : schedule_(schedule) {}
  void anchor(int impact, double t_s) {
    first_ = impact;
    times_.assign(1, t_s);
  }
  double at(int impact) {
    if (times_.empty() || impact < first_) return NAN;
    while (static_cast<int>(times_.size()) <= impact - first_) {
      const int j = first_ + static_cast<int>(times_.size());
      times_.push_back(times_.back() + schedule_->flight_time_s(j));
    }
    return times_[static_cast<size_t>(impact - first_)];
  }

 private:
  const ReferenceSchedule* schedule_;
  int first_ = 0;
  std::vector<double> times_;
};

class WiperFeedback final : public WiperBlindController {
 public:
  WiperFeedback(const WiperCommonParameters& common, double kappa, bool pattern_feedforward,
                bool accelerating, ReferenceSchedule reference)
      : WiperBlindController(common), kappa_(kappa), pattern_feedforward_(pattern_feedforward),
        accelerating_(accelerating), reference_(std::move(reference)), times_(&reference_) {}
  WiperFeedback(const WiperFeedback&) = delete;  // times_ points into reference_
  WiperFeedback& operator=(const WiperFeedback&) = delete;

 private:
  double kappa_;
  bool pattern_feedforward_;
  bool accelerating_;
  ReferenceSchedule reference_;
  ReferenceTimes times_;

  bool plan_next(const WiperImpact& impact, bool closing) override;
  bool plan_hit(const WiperImpact& impact) override;
  ArmSetpoint closed_loop_setpoint(int arm, double t_s) const override;
  double pattern_rate(int next_impact) const;
};

double WiperFeedback::pattern_rate(int j) const {
  // The steady state of the reference pattern around impact j: flights
  // T0 = flight(j) arriving, T1 = flight(j+1) leaving, T2 = flight(j+2).
  const double g = constants().g_mps2, e = constants().restitution, a = observer().alpha();
  const double a2 = a * a;
  const double T0 = reference_.flight_time_s(j), T1 = reference_.flight_time_s(j + 1);
  const double T2 = reference_.flight_time_s(j + 2);
  const double Vn_in = g / (2.0 * a2) * (a2 * T0 + T1);   // (7.6) at impact j - 1
  const double Vn_out = g / (2.0 * a2) * (a2 * T1 + T2);  // (7.6) at impact j
  const double R = (1.0 + a2) * g * T0 * T1 / (4.0 * a2); // (6.51)
  return a * (Vn_out - e * Vn_in) / ((1.0 + e) * R);      // alpha S_dot/R, (6.24)
}

bool WiperFeedback::plan_next(const WiperImpact& impact, bool closing) {
  const WiperEstimate& s = impact.estimate;
  const WiperFlight& flight = impact.next;
  const int k = impact.index;
  if (closing) times_.anchor(k, s.t_s);
  const double g = constants().g_mps2, e = constants().restitution, a = observer().alpha();
  const double a2 = a * a;
  const double t_u = s.t_s + flight.time_s;                                   // (7.4)
  const double t2 = times_.at(k + 2), t3 = times_.at(k + 3);
  const double Vn_rho =
      g / (2.0 * a2) * (t3 - t_u) - g * (1.0 - a2) / (2.0 * a2) * (t2 - t_u);  // (7.6)
  const double S_dot_u = (Vn_rho - e * flight.Vn_before) / (1.0 + e);         // (7.5)
  const double R_u = flight.R_next;                                            // (7.7)
  const WiperPeriodOne& p1 = orbit();
  double factor = kappa_ * (S_dot_u / p1.S_dot) * (p1.R / R_u) + (1.0 - kappa_);  // (7.8)
  if (pattern_feedforward_)
    factor = (kappa_ * a * S_dot_u / R_u + (1.0 - kappa_) * pattern_rate(k + 1)) / p1.mu_dot;
  if (!std::isfinite(factor) || !(R_u > 0.0)) return false;
  sinusoid_[1 - s.arm] = {t_u, std::clamp(factor, 0.0, kMaxFactor)};
  return true;
}

bool WiperFeedback::plan_hit(const WiperImpact& impact) {
  // The arm just hit keeps its amplitude and aims one reference flight after
  // t_u[k+1], where its own next impact (k+2) is due.
  const WiperEstimate& s = impact.estimate;
  const int k = impact.index;
  const double anchor = s.t_s + impact.next.time_s + (times_.at(k + 2) - times_.at(k + 1));
  if (!std::isfinite(anchor)) return false;
  sinusoid_[s.arm].anchor_s = anchor;
  return true;
}

ArmSetpoint WiperFeedback::closed_loop_setpoint(int arm, double t_s) const {
  if (!accelerating_) return WiperBlindController::closed_loop_setpoint(arm, t_s);
  // sin(-phi*) = -sin(phi*), cos unchanged: zero and the same rate at the
  // anchor, the opposite acceleration.
  WiperPeriodOne accelerating = orbit();
  accelerating.phase_rad = -accelerating.phase_rad;
  return sinusoid_[arm].at(t_s, accelerating);
}

}  // namespace

void register_wiper_feedback(ControllerRegistry& registry) {
  ControllerInfo info = wiper_blind_controller_info(
      "wiper_feedback",
      "Chapter 7's blind feedback of Wiper: observer (7.3), tracking of reference impact "
      "times (7.4)-(7.7), smooth sinusoidal actuation (7.8)-(7.9)",
      {
          {"kappa_fb", "", 0.4, 0.0, 1.0,
           "feedback gain of (7.8): 0 is the open-loop sinusoid re-anchored on the "
           "predicted impacts, 1 the full observer-based tracking"},
          {"pattern_feedforward", "", 0.0, 0.0, 1.0,
           "0: S_dot*, R* of (7.8) at their period-one values (the thesis); 1: the "
           "reference pattern's own steady rate in the (1 - kappa_fb) term"},
          {"impact_acceleration_sign", "", -1.0, -1.0, 1.0,
           "-1: (7.8), the arm decelerating at each closed-loop impact; 1: the accelerating "
           "branch (-phi* in (7.8)), the same impact rate with the opposite acceleration"},
      });
  info.create = [](const ParameterValues& values, const ReferenceSchedule& reference) {
    const WiperCommonParameters common = wiper_common_parameters("wiper_feedback", values);
    require_nominal_impact_position("wiper_feedback", reference);
    const double pattern = values.number("pattern_feedforward");
    if (pattern != 0.0 && pattern != 1.0)
      throw ParameterError("wiper_feedback.pattern_feedforward", format_number(pattern), "0 or 1");
    const double sign = values.number("impact_acceleration_sign");
    if (sign != -1.0 && sign != 1.0)
      throw ParameterError("wiper_feedback.impact_acceleration_sign", format_number(sign), "-1 or 1");
    return std::unique_ptr<Controller>(std::make_unique<WiperFeedback>(
        common, values.number("kappa_fb"), pattern == 1.0, sign == 1.0, reference));
  };
  registry.add(std::move(info));
}

}  // namespace wiper::controllers

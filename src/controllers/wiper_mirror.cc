// wiper_mirror: a blind mirror law for Wiper, the Wiper form of (4.16) derived
// in docs/wiper-mirror-law.md. Each arm mirrors the puck's ESTIMATED distance
// to it, scaled by a factor that regulates the puck's normal energy toward
// that arm; the estimate is the observer's (7.3), so the law needs impact
// times only.
//
//   inputs      measured impacts (time, arm); the arms' measured mu, mu_dot
//   outputs     both arms' setpoints (intrinsic angle [rad], rate, acceleration)
//   parameters  kappa1 [s^2/m^2], the energy gain of (4.16), in scaled units
//               and the common ones of wiper_blind_controller.h (the sinusoid's
//               amplitude_deg and omega_radps serve the open-loop start-up and
//               the fallback only)
//   reference   flight_times_s: the mean flight T_rho of the segment in force
//               sets the normal-speed reference |Vn|_rho = (1 + alpha^2) g
//               T_rho/(2 alpha^2) ((6.55) with pi/omega = T_rho); position_ref = 0
//   equations   observer (7.3); the flight (6.2), (6.5), (7.7); the impact rule
//               (6.59); the blind mirror law (4.16)
//
// After impact k on arm a, with the estimate (Vr, Vn, R) and the predicted
// flight (|Vn^-|, R_u) to the other arm b, for tau = t - t[k] (scaled, both
// distances fall under g):
//   D_b(tau) = 2 R/(1 + alpha^2) + (2 Vr - (1 - alpha^2) Vn) tau/(1 + alpha^2) - g tau^2/2
//   D_a(tau) = Vn tau - g tau^2/2
//   c = (1 - e)/(1 + e) + kappa1 (E_rho - E),  E = |Vn^-|^2/2,  E_rho = |Vn|_rho^2/2
//   mu_b(t) = -c alpha D_b(tau)/R_u,   mu_a(t) = -c alpha D_a(tau)/R
// At the impact on b (D_b = 0) mu_b = 0 and R_u mu_dot_b/alpha = c |Vn^-|, so
// (6.59) returns |Vn| = (1 + (1 + e) kappa1 (E_rho - E)) |Vn^-|: elastic at the
// reference, dissipating above it, pumping below. c is clamped to [0, 1].

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <utility>
#include <vector>

#include "controllers/builtins.h"
#include "controllers/wiper_blind_controller.h"

namespace wiper::controllers {

namespace {

// mu(t) = -gain (D0 + D_dot0 tau - g tau^2/2): a quadratic, so the setpoint is exact.
struct MirrorLaw {
  double t0_s = 0, D0 = 0, D_dot0 = 0, gain = 0;
};

class WiperMirror final : public WiperBlindController {
 public:
  WiperMirror(const WiperCommonParameters& common, double kappa1, ReferenceSchedule reference)
      : WiperBlindController(common), kappa1_(kappa1), reference_(std::move(reference)) {}

 private:
  double kappa1_;
  ReferenceSchedule reference_;
  MirrorLaw law_[kMaxArms];

  bool plan_next(const WiperImpact& impact, bool closing) override;
  bool plan_hit(const WiperImpact& impact) override;
  double factor(const WiperImpact& impact) const;
  ArmSetpoint closed_loop_setpoint(int arm, double t_s) const override;
};

double WiperMirror::factor(const WiperImpact& impact) const {
  const double g = constants().g_mps2, e = constants().restitution, a = observer().alpha();
  const double a2 = a * a;
  const std::vector<double>& pattern = reference_.at(impact.index + 1).flight_times_s;
  const double T_rho =
      std::accumulate(pattern.begin(), pattern.end(), 0.0) / static_cast<double>(pattern.size());
  const double Vn_rho = (1.0 + a2) * g * T_rho / (2.0 * a2);  // (6.55), pi/omega -> T_rho
  const double Vn_in = impact.next.Vn_before;
  const double c = (1.0 - e) / (1.0 + e) + kappa1_ * 0.5 * (Vn_rho * Vn_rho - Vn_in * Vn_in);  // (4.16)
  return std::isfinite(c) ? std::clamp(c, 0.0, 1.0) : NAN;
}

bool WiperMirror::plan_next(const WiperImpact& impact, bool /*closing*/) {
  const WiperEstimate& s = impact.estimate;
  const double c = factor(impact), a = observer().alpha(), a2 = a * a;
  if (!std::isfinite(c) || !(impact.next.R_next > 0.0)) return false;
  law_[1 - s.arm] = {s.t_s, 2.0 * s.R / (1.0 + a2), (2.0 * s.Vr - (1.0 - a2) * s.Vn) / (1.0 + a2),
                     c * a / impact.next.R_next};
  return true;
}

bool WiperMirror::plan_hit(const WiperImpact& impact) {
  const WiperEstimate& s = impact.estimate;
  const double c = factor(impact);
  if (!std::isfinite(c) || !(s.R > 0.0)) return false;
  law_[s.arm] = {s.t_s, 0.0, s.Vn, c * observer().alpha() / s.R};
  return true;
}

ArmSetpoint WiperMirror::closed_loop_setpoint(int arm, double t_s) const {
  const MirrorLaw& law = law_[arm];
  const double g = constants().g_mps2, tau = t_s - law.t0_s;
  return {-law.gain * (law.D0 + law.D_dot0 * tau - 0.5 * g * tau * tau),
          -law.gain * (law.D_dot0 - g * tau), law.gain * g};
}

}  // namespace

void register_wiper_mirror(ControllerRegistry& registry) {
  ControllerInfo info = wiper_blind_controller_info(
      "wiper_mirror",
      "Blind mirror law for Wiper ((4.16) per arm on the observer's (7.3) estimate of the "
      "puck's distance and normal energy; docs/wiper-mirror-law.md)",
      {
          {"kappa1", "s^2/m^2", 0.05, 0.0, 1.0,
           "energy gain of the blind mirror law (4.16), on the scaled normal energy "
           "|Vn^-|^2/2 toward the arm to be hit"},
      });
  info.create = [](const ParameterValues& values, const ReferenceSchedule& reference) {
    const WiperCommonParameters common = wiper_common_parameters("wiper_mirror", values);
    require_nominal_impact_position("wiper_mirror", reference);
    return std::unique_ptr<Controller>(
        std::make_unique<WiperMirror>(common, values.number("kappa1"), reference));
  };
  registry.add(std::move(info));
}

}  // namespace wiper::controllers

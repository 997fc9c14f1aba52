// blind_mirror: the mirror law driven by impact times only (Section 4.2.6).
//
//   inputs      measured impact times (ImpactEvent, arm 0) and the paddle's
//               measured position and rate at each tick (ArmMeasurement)
//   outputs     the paddle's setpoint (position, rate, acceleration), clamped
//               to the paddle's range
//   constants   estimated e and g of PlantConstants
//   reference   position_ref = s_rho [m] (the mirror's origin; the thesis's
//               s_rho = 0) and velocity_ref = v_rho [m/s] (> 0): the reference
//               energy E_rho = g s_rho + v_rho^2 / 2
//   parameters  kappa1 [s^2/m^2]: the energy gain of (4.16), default 0.025
//               (the thesis's trade-off, Section 4.3.2)
//               noise_level [-]: eps_nl of (4.24) (Fig. 4.5); noise_seed
//               window [-]: acceptance window, fraction of the predicted flight
//
// Equations (ball_axis.cc, ball_observer.cc):
//   (4.14)  v_hat[k] from the last two measured impact times and the paddle's
//           measured s[k-1], s[k], s_dot[k]; (4.24) multiplies it by 1 + nu eps_nl
//   (4.16)  s(t) = (-(1-e)/(1+e) - kappa1 (E_rho - E_hat)) beta_hat(t), with
//           beta_hat(t) = s[k] + v_hat[k] (t - t[k]) - g/2 (t - t[k])^2 and
//           E_hat = g s[k] + v_hat[k]^2 / 2, for t[k] <= t < t[k+1]; written
//           about s_rho: s - s_rho = gain (beta_hat - s_rho). The gain is kept in
//           [-1, 0]: at 0 the paddle waits at s_rho and the ball loses energy by e^2
//           per impact; a positive gain would follow the ball down at impact.
//
// A new segment never starts above the estimated ball (ball_axis.h). Fallback
// and faults as for deadbeat (deadbeat.cc): the open-loop sinusoid (3.7) before
// two consistent impacts and after three rejected or three assumed impacts in a
// row; a missing impact is assumed to have happened when beta_hat met s_rho.
#include "controllers/ball_controller.h"
#include "controllers/builtins.h"

namespace wiper::controllers {

void register_blind_mirror(ControllerRegistry& registry) {
  ControllerInfo info;
  info.name = "blind_mirror";
  info.summary = "blind mirror law (4.16): the mirror law (3.18) on the ball estimated from "
                 "impact times (4.14), noise (4.24)";
  info.plants = {PlantKind::kBall};
  info.parameters = {
      {"kappa1", "s^2/m^2", 0.025, 0.0, 10.0, "energy gain kappa1 of (4.16)"},
      noise_level_parameter(), noise_seed_parameter(), window_parameter()};
  info.needs_reference = true;
  info.needs_flight_times = false;
  info.create = [](const ParameterValues& values, const ReferenceSchedule& reference) {
    require_positive_velocity(reference);
    BallAxisSettings settings = ball_settings("blind_mirror", values, BallLaw::kBlindMirror, false);
    settings.kappa1 = values.number("kappa1");
    return std::make_unique<BallController>(settings, reference);
  };
  registry.add(std::move(info));
}

}  // namespace wiper::controllers

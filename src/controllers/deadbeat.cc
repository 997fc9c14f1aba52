// deadbeat, deadbeat_integral: the blind piecewise-quadratic output feedback of
// the bouncing ball (Sections 4.2.3-4.2.5 and 4.3.3).
//
//   inputs      measured impact times (ImpactEvent, arm 0) and the paddle's
//               measured position and rate at each tick (ArmMeasurement)
//   outputs     the paddle's setpoint: position, rate and acceleration of (4.7),
//               clamped to the paddle's range
//   constants   estimated e and g of PlantConstants (the plant's may differ)
//   reference   deadbeat: position_ref = s_rho [m], velocity_ref = v_rho [m/s]
//               (> 0) of the segment in force at each impact number;
//               deadbeat_integral: position_ref = s_rho and flight_times_s, the
//               reference impact times t_rho[j] anchored at the first measured
//               impact (t_rho[1] = t[1])
//   parameters  gamma_mps2 [m/s^2]: the acceleration of (4.7), a number or
//                 gamma_stat (4.20) / gamma_dyn (4.21) from the estimated e
//               noise_level [-]: eps_nl of (4.24) (Fig. 4.5); noise_seed
//               window [-]: acceptance window, fraction of the predicted flight
//
// Equations (ball_axis.cc, ball_observer.cc):
//   (4.14)  v_hat[k] = e g/2 (t[k]-t[k-1]) - e (s[k]-s[k-1])/(t[k]-t[k-1]) + (1+e) s_dot[k]
//   (4.5)   t_u[k+1] = t[k] + (v_hat[k] + sqrt(v_hat[k]^2 - 2g(s_rho[k+1] - s[k]))) / g
//   (4.6)   s_dot_u[k+1] = (v_rho[k+1] - e sqrt(v_hat[k]^2 - 2g(s_rho[k+1] - s[k]))) / (1+e)
//   (4.7)   s(t) = s_rho[k+1] + s_dot_u[k+1](t - t_u[k+1]) + gamma/2 (t - t_u[k+1])^2,
//           re-initialised at each impact (Proposition 1, (4.15))
//   (4.25)  integral form: v_rho[k+1] = (s_rho[k+2] - s_rho[k+1]) / (t_rho[k+2] - t_u[k+1])
//                                       + g/2 (t_rho[k+2] - t_u[k+1]),
//           so that (4.26) holds in steady state; t_rho[k+2] - t_u[k+1] is kept
//           within [0.5, 1.5] reference flights (a saturated phase error) and a
//           reference slot more than half a flight past is skipped
//
// Impacts are numbered from 1, the first measured one: the observer runs from
// the 2nd, and the state reaches the reference at the 3rd (Proposition 1).
//
// Fallback (before two consistent impacts, and after a fault): the open-loop
// sinusoid (3.7) on the period-one orbit of the reference flight time, with
// impact acceleration gamma_stat (HolmesSinusoid). Faults: an impact outside
// the window around the predicted time, or whose flight is not ballistic, is
// rejected (false or late detection); with no impact accepted by the end of the
// window, it is assumed to have happened as planned (missed detection); three
// rejections or three assumed impacts in a row fall back to the sinusoid until
// two consistent impacts are seen again. Never NaN: every plan is checked, and
// the command is clamped to the arm's range.
#include "controllers/ball_controller.h"
#include "controllers/builtins.h"

namespace wiper::controllers {

namespace {

std::vector<ParameterSpec> deadbeat_parameters() {
  return {gamma_parameter(), noise_level_parameter(), noise_seed_parameter(), window_parameter()};
}

}  // namespace

void register_deadbeat(ControllerRegistry& registry) {
  ControllerInfo proportional;
  proportional.name = "deadbeat";
  proportional.summary =
      "blind piecewise-quadratic deadbeat tracking of (s_rho, v_rho) from impact times: "
      "(4.5)-(4.7), observer (4.14), noise (4.24)";
  proportional.plants = {PlantKind::kBall};
  proportional.parameters = deadbeat_parameters();
  proportional.needs_reference = true;
  proportional.needs_flight_times = false;
  proportional.create = [](const ParameterValues& values, const ReferenceSchedule& reference) {
    require_positive_velocity(reference);
    return std::make_unique<BallController>(
        ball_settings("deadbeat", values, BallLaw::kDeadbeat, true), reference);
  };
  registry.add(std::move(proportional));

  ControllerInfo integral;
  integral.name = "deadbeat_integral";
  integral.summary =
      "deadbeat tracking of reference impact times (phase), the integral form (4.25)-(4.26) "
      "of (4.15)";
  integral.plants = {PlantKind::kBall};
  integral.parameters = deadbeat_parameters();
  integral.needs_reference = true;
  integral.needs_flight_times = true;
  integral.create = [](const ParameterValues& values, const ReferenceSchedule& reference) {
    return std::make_unique<BallController>(
        ball_settings("deadbeat_integral", values, BallLaw::kDeadbeatIntegral, true), reference);
  };
  registry.add(std::move(integral));
}

}  // namespace wiper::controllers

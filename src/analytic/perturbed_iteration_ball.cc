// The 1D bouncing ball, exact (3.4)-(3.6) or small-amplitude map, iterated
// impact by impact from its period-n orbit's perturbed fixed point.

#include <cmath>

#include "analytic/ball_exact.h"
#include "analytic/ball_map.h"
#include "analytic/ball_orbits.h"
#include "analytic/jacobian.h"
#include "analytic/motion.h"
#include "analytic/perturbed_iteration.h"
#include "core/units.h"

namespace wiper::analytic {

IterationOutcome iterate_ball(const IterationRequest& request) {
  const ModelParameters& options = request.model;
  const BallModel model = options.ball_model();
  const double amplitude = options.amplitude(), omega = options.omega_radps, g = model.g_mps2;
  const BallOrbit orbit = period_n_orbit(model, amplitude, omega, options.n);
  const SinusoidalMotion paddle(amplitude, omega);
  // Perturb both scaled coordinates of (4.1), ((omega/g) v, omega t), by the
  // same relative amount of the orbit's scale n pi.
  const double scale = options.n * kPi;
  BallState state = orbit.fixed_point;
  state.v_mps += request.perturbation * scale * g / omega;
  state.t_s += request.perturbation * scale / omega;
  state.s_m = paddle.at(state.t_s).position;

  IterationOutcome outcome;
  outcome.spectral_radius = analyse_spectrum(finite_difference_jacobian(
                                model, amplitude, omega, options.n, options.ball_dynamics()))
                                .spectral_radius;
  IterationTable& table = outcome.impacts;
  table.columns = {"impact", "t_s", "s_m", "v_mps", "error"};
  std::vector<double> errors;
  for (int k = 0; k <= request.returns; ++k) {
    const double t_orbit = orbit.fixed_point.t_s + k * orbit.flight_time_s;
    const double error = std::hypot(omega / g * (state.v_mps - orbit.velocity_mps),
                                    omega * (state.t_s - t_orbit)) / scale;
    errors.push_back(error);
    table.add_row().add(k).add(state.t_s).add(state.s_m).add(state.v_mps).add(error);
    if (k == request.returns) break;
    const BallStep step = options.kind == ModelKind::kBall ? step_ball_exact(model, paddle, state)
                                                           : step_ball_map(model, paddle, state);
    if (step.event != BallEvent::kImpact) {
      outcome.lost_reason = "the ball stopped bouncing after impact " + std::to_string(k) + ": " +
                            to_string(step.event);
      break;
    }
    state = step.next;
  }
  outcome.error_column = 5;
  outcome.returns_done = static_cast<int>(errors.size()) - 1;
  outcome.initial_error = errors.front();
  outcome.final_error = errors.back();
  outcome.observed_rate = contraction_rate(errors);
  return outcome;
}

}  // namespace wiper::analytic

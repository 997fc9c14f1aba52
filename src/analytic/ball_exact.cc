#include "analytic/ball_exact.h"

#include <algorithm>
#include <cmath>

#include "analytic/root_finding.h"

namespace wiper::analytic {

namespace {

// (3.4): the ball's flight from the state it leaves.
struct Flight {
  double t0, s0, v0, g;
  double position(double t) const {
    const double tau = t - t0;
    return s0 + v0 * tau - 0.5 * g * tau * tau;
  }
  double velocity(double t) const { return v0 - g * (t - t0); }
};

}  // namespace

BallStep step_ball_exact(const BallModel& model, const Motion& paddle, const BallState& state,
                         const BallSearchOptions& options) {
  model.validate();
  const double g = model.g_mps2, e = model.restitution;
  const Flight flight{state.t_s, state.s_m, state.v_mps, g};
  const MotionSample start = paddle.at(state.t_s);
  const double gap0 = state.s_m - start.position;
  const double relative_speed = std::abs(state.v_mps - start.velocity);
  const double climb_speed = std::sqrt(2.0 * g * std::abs(gap0));
  // Time scale of the flight relative to the paddle under gravity alone: the
  // gap's parabola lasts about twice this.
  const double relative_flight_s = (relative_speed + climb_speed) / g;
  // A paddle that first retreats (or is caught later) stretches the flight up
  // to the ball's own ballistic time plus a few of the motion's time scales.
  const double motion_step_s = paddle.sampling_step_s();
  double horizon_s = options.horizon_s;
  if (!(horizon_s > 0.0)) {
    horizon_s = 4.0 * (std::abs(state.v_mps) + relative_speed + climb_speed) / g;
    if (std::isfinite(motion_step_s)) horizon_s += 256.0 * motion_step_s;
    horizon_s = std::max(horizon_s, options.min_horizon_s);
  }
  // 32 samples per relative flight resolve the parabola's single extremum; the
  // floor horizon / 4096 bounds the work when the relative flight is tiny
  // (a first-step hop is still caught: first_crossing splits it at its maximum).
  const double step_s =
      std::min(motion_step_s, std::max(relative_flight_s / 32.0, horizon_s / 4096.0));

  const GapFunction gap = [&](double t) {
    const MotionSample s = paddle.at(t);
    return GapSample{flight.position(t) - s.position, flight.velocity(t) - s.velocity};
  };
  const CrossingSearch search{step_s, horizon_s, options.time_tolerance_s,
                              options.gap_tolerance_m};
  const Crossing crossing = first_crossing(gap, state.t_s, search);

  BallStep step;
  switch (crossing.status) {
    case CrossingStatus::kFound: {
      const double t = crossing.time;
      const MotionSample s = paddle.at(t);
      step.event = BallEvent::kImpact;
      step.v_before_mps = flight.velocity(t);
      // (3.5): v[k+1] - sdot = -e (v^-[k+1] - sdot).
      step.next = {t, s.position, (1.0 + e) * s.velocity - e * step.v_before_mps};
      break;
    }
    case CrossingStatus::kGrazing:
      step.event = BallEvent::kGrazing;
      step.next = {crossing.time, flight.position(crossing.time),
                   flight.velocity(crossing.time)};
      break;
    case CrossingStatus::kSticking:
      step.event = BallEvent::kSticking;
      step.next = state;
      break;
    case CrossingStatus::kNone:
      step.event = BallEvent::kNoImpact;
      step.next = {crossing.time, flight.position(crossing.time),
                   flight.velocity(crossing.time)};
      break;
  }
  return step;
}

BallRun run_ball_exact(const BallModel& model, const Motion& paddle, const BallState& start,
                       int impacts, const BallSearchOptions& options) {
  model.validate();
  BallRun run;
  run.steps.reserve(static_cast<std::size_t>(std::max(impacts, 0)));
  BallState state = start;
  for (int k = 0; k < impacts; ++k) {
    run.steps.push_back(step_ball_exact(model, paddle, state, options));
    if (run.steps.back().event != BallEvent::kImpact) break;
    state = run.steps.back().next;
  }
  return run;
}

}  // namespace wiper::analytic

#include "analytic/ball_map.h"

#include <algorithm>

namespace wiper::analytic {

BallStep step_ball_map(const BallModel& model, const Motion& paddle, const BallState& state) {
  model.validate();
  BallStep step;
  if (!(state.v_mps > 0.0)) {
    step.event = BallEvent::kSticking;
    step.next = state;
    return step;
  }
  const double g = model.g_mps2, e = model.restitution;
  const double t = state.t_s + 2.0 * state.v_mps / g;  // back to the same height
  const MotionSample s = paddle.at(t);
  step.event = BallEvent::kImpact;
  step.v_before_mps = -state.v_mps;
  step.next = {t, s.position, e * state.v_mps + (1.0 + e) * s.velocity};  // (3.5)
  return step;
}

BallRun run_ball_map(const BallModel& model, const Motion& paddle, const BallState& start,
                     int impacts) {
  model.validate();
  BallRun run;
  run.steps.reserve(static_cast<std::size_t>(std::max(impacts, 0)));
  BallState state = start;
  for (int k = 0; k < impacts; ++k) {
    run.steps.push_back(step_ball_map(model, paddle, state));
    if (run.steps.back().event != BallEvent::kImpact) break;
    state = run.steps.back().next;
  }
  return run;
}

}  // namespace wiper::analytic

#pragma once
// The small-amplitude ("high bounce") bouncing-ball map of Holmes (1982): the
// paddle's displacement is neglected in the flight, so the ball always falls
// back to the height it left, after 2 v[k] / g; only the paddle's velocity
// enters the impact rule (3.5):
//   t[k+1] = t[k] + 2 v[k] / g,
//   v[k+1] = e v[k] + (1 + e) sdot(t[k+1]).
// Its Jacobian determinant is e (dt[k+1] depends on dv[k] alone, and
// dv[k+1] = e dv[k] + ...), whereas the exact model's (ball_exact.h) is e^2:
// the two agree on the period-n fixed points but not on their stability; the
// map's period-doubling edge is Gamma = sqrt((n pi (1-e)/(1+e))^2 + 1) (the
// "+1" form of (6.43)), the exact model's is (3.17).

#include "analytic/ball_model.h"
#include "analytic/motion.h"

namespace wiper::analytic {

// One application of the map. The reported s_m is the paddle's position at
// t[k+1], for information only: the map itself never uses it. A state with
// v[k] <= 0 cannot fly in this map: kSticking, state unchanged.
BallStep step_ball_map(const BallModel& model, const Motion& paddle, const BallState& state);

// Up to `impacts` steps; stops at the first non-impact event.
BallRun run_ball_map(const BallModel& model, const Motion& paddle, const BallState& start,
                     int impacts);

}  // namespace wiper::analytic

#pragma once
// The exact event-driven bouncing ball for any paddle motion s(t): the ball
// flies ballistically from the paddle (3.4) and the next impact is the first
// instant the gap b(t) - s(t) closes, at the paddle's true position then; the
// impact rule is Newton's (3.5). Unlike the small-amplitude map (ball_map.h) it
// makes no assumption on the paddle's amplitude. Its Jacobian in (t, v) has
// determinant e u[k] / u[k+1] = e^2 u^-[k] / u^-[k+1], with u the relative
// (ball minus paddle) speeds at separation and approach: the flight contributes
// -u[k] / u^-[k+1], the impact -e. At a periodic orbit the ratio is 1, so the
// determinant is e^2, against e for the small-amplitude map.

#include "analytic/ball_model.h"
#include "analytic/motion.h"

namespace wiper::analytic {

struct BallSearchOptions {
  // Give up after this long; 0 chooses a horizon from the flight's own time
  // scales (see step_ball_exact), long enough for any bounded paddle motion
  // whose speed is comparable to the ball's.
  double horizon_s = 0.0;
  double min_horizon_s = 1.0;         // floor of the automatic horizon
  double time_tolerance_s = 1e-15;    // Brent's tolerance on the impact instant
  double gap_tolerance_m = 1e-12;     // |b - s| below this at a minimum is a graze
};

// One flight and impact from `state`. The ball starts at (state.t_s, state.s_m)
// with velocity state.v_mps; s_m may lie above the paddle (a thrown ball), and
// equals the paddle's position after an impact. The impact time is exact to
// about time_tolerance_s (plus rounding, ~1e-16 t).
BallStep step_ball_exact(const BallModel& model, const Motion& paddle, const BallState& state,
                         const BallSearchOptions& options = {});

// Up to `impacts` steps; stops at the first non-impact event (grazing, sticking,
// no impact), which is then the last step of the run.
BallRun run_ball_exact(const BallModel& model, const Motion& paddle, const BallState& start,
                       int impacts, const BallSearchOptions& options = {});

}  // namespace wiper::analytic

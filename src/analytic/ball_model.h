#pragma once
// The 1D bouncing ball of Chapter 3 (Holmes 1982; Guckenheimer and Holmes 1986):
// a ball under gravity g above a paddle whose vertical position s(t) is a
// prescribed Motion, with Newton's impact rule of restitution e. This header
// holds the model (constant parameters), the impact state, and the vocabulary
// shared by the exact model (ball_exact.h) and the small-amplitude map
// (ball_map.h).

#include <vector>

namespace wiper::analytic {

struct BallModel {
  double g_mps2 = 9.81;      // gravity along the paddle's axis
  double restitution = 0.7;  // Newton's coefficient e
  // Refuses e outside [0, 1] and g <= 0.
  void validate() const;
};

// The state after impact k (Section 3.2): impact time t[k], impact position s[k]
// (the paddle's position then) and the ball's post-impact velocity v[k].
struct BallState {
  double t_s = 0;
  double s_m = 0;
  double v_mps = 0;
};

// How one step of a ball model ended.
enum class BallEvent {
  kImpact,    // the ball hit the paddle: `next` is the state after that impact
  kGrazing,   // it touched the paddle tangentially (no impact, no transversal crossing)
  kSticking,  // it cannot leave the paddle: no flight at all
  kNoImpact,  // no impact before the search horizon
};
const char* to_string(BallEvent event);

struct BallStep {
  BallEvent event = BallEvent::kNoImpact;
  // kImpact: the state after impact k+1. kGrazing / kNoImpact: the time of the
  // touch or of the horizon, with the ball's position and velocity then.
  // kSticking: the starting state, unchanged.
  BallState next;
  double v_before_mps = 0;  // the ball's pre-impact velocity v^-[k+1] (kImpact only)
};

// A sequence of steps; it stops at the first step that is not an impact, which
// is then the last element (so the caller sees why the run ended).
struct BallRun {
  std::vector<BallStep> steps;
  bool completed(int impacts) const;  // all `impacts` steps were impacts
};

}  // namespace wiper::analytic

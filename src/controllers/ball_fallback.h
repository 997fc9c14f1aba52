#pragma once
// What a blind ball axis does when it does not know where the ball is (before
// two consistent impacts, after a fault): the open-loop sinusoid (3.7) on the
// period-one orbit of the reference flight (HolmesSinusoid), which keeps a
// bouncing ball bouncing; and, when no impact has been measured for two
// reference flights (the ball may rest on the arm: the sinusoid's deceleration,
// Gamma g < g, cannot release it), a toss: the arm accelerates up at 2 g to
// half the reference velocity, then decelerates at 3 g (faster than gravity,
// so a resting ball takes off), and the sinusoid restarts from its trough.
// Starting, it never jumps up: its trough is lowered to the arm's position.

#include "controllers/ball_observer.h"

namespace wiper::controllers {

class BallFallback {
 public:
  // The sinusoid starts at its trough, lowered to the arm's position now when
  // that is below it: the arm never jumps up onto a ball it no longer sees.
  void start(double e, double g, double flight_s, double center_m, double t_s,
             double arm_position_m);
  void impact_measured(double t_s) { last_event_s_ = t_s; }
  ArmSetpoint at(double t_s);  // advances the toss's state
  bool tossing() const { return tossing_; }
  int tosses() const { return tosses_; }

 private:
  double e_ = 0.7, g_ = 9.81, flight_s_ = 1.0, center_m_ = 0;
  HolmesSinusoid sinusoid_;
  double last_event_s_ = 0;
  bool tossing_ = false;
  Quadratic up_, down_;
  double switch_s_ = 0, end_s_ = 0;
  int tosses_ = 0;
  void start_toss(double t_s);
};

}  // namespace wiper::controllers

// The blind mirror law (4.16) of the thesis, written as a user would write it
// from the equations: the mirror law driven by impact times only.
//
// From two consecutive measured impacts at t[k-1], t[k] and the paddle's
// measured positions s[k-1], s[k] (the ball is on the paddle at an impact),
// the ball's flight is a parabola: its velocity after impact k-1 is
//     v[k-1]+ = (s[k] - s[k-1] + g T^2 / 2) / T,  T = t[k] - t[k-1],
// so just before impact k it is v[k]- = v[k-1]+ - g T, and after it, with the
// paddle's measured rate s_dot[k] and the estimated restitution e,
//     v[k]+ = -e v[k]- + (1 + e) s_dot[k]                       (4.14)
// The estimated ball is then beta(t) = s[k] + v[k]+ (t - t[k]) - g (t - t[k])^2 / 2,
// with energy E = g s[k] + v[k]+^2 / 2, and the paddle mirrors it:
//     s(t) = (-(1 - e) / (1 + e) - kappa1 (E_ref - E)) beta(t)     (4.16)
// with the gain kept in [-1, 0] and E_ref = v_ref^2 / 2 (reference position 0).
// Before two impacts are measured the paddle waits at 0.
#include <algorithm>

#include <wiper/controller.hpp>

class BlindMirror {
 public:
  static constexpr const char* name = "user_blind_mirror";
  static constexpr unsigned plants = wiper::sdk::kBall;
  static constexpr wiper::sdk::Parameter parameters[] = {
      {"kappa1", "s^2/m^2", 0.025, 0.0, 10.0, "energy gain kappa1 of (4.16)"},
      {"velocity_ref_mps", "m/s", 4.905, 0.01, 100.0, "reference post-impact velocity v_ref"},
  };

  explicit BlindMirror(const wiper::sdk::Parameters& p)
      : kappa1_(p.get("kappa1")), v_ref_(p.get("velocity_ref_mps")) {}

  void reset(const wiper::sdk::PlantConstants& plant, double) {
    g_ = plant.g_mps2;
    e_ = plant.restitution;
    min_ = plant.arm_min[0];
    max_ = plant.arm_max[0];
    impacts_ = 0;
  }

  void on_impact(const wiper::sdk::Impact& impact) {
    const double s = last_.position[0], s_dot = last_.velocity[0];
    if (impacts_ > 0) {
      const double T = impact.t_s - t_;
      const double v_after_previous = (s - s_ + 0.5 * g_ * T * T) / T;
      const double v_before = v_after_previous - g_ * T;
      v_ = -e_ * v_before + (1.0 + e_) * s_dot;  // (4.14)
      const double energy = g_ * s + 0.5 * v_ * v_;
      gain_ = std::clamp(-(1.0 - e_) / (1.0 + e_) - kappa1_ * (0.5 * v_ref_ * v_ref_ - energy), -1.0, 0.0);
    }
    t_ = impact.t_s;
    s_ = s;
    ++impacts_;
  }

  wiper::sdk::Command on_tick(const wiper::sdk::Arms& arms) {
    last_ = arms;
    wiper::sdk::Command command{};
    if (impacts_ < 2) return command;  // waits at 0
    const double tau = arms.t_s - t_;
    const double beta = s_ + v_ * tau - 0.5 * g_ * tau * tau;  // the estimated ball
    command.position[0] = std::clamp(gain_ * beta, min_, max_);  // (4.16)
    command.velocity[0] = gain_ * (v_ - g_ * tau);
    command.acceleration[0] = -gain_ * g_;
    return command;
  }

 private:
  double kappa1_, v_ref_;
  double g_ = 9.81, e_ = 0.7, min_ = -1, max_ = 1;
  wiper::sdk::Arms last_{};
  long impacts_ = 0;
  double t_ = 0, s_ = 0, v_ = 0, gain_ = 0;
};

WIPER_CONTROLLER_PLUGIN(BlindMirror)

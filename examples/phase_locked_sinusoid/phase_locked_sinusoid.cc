// A sinusoid phase-locked to the measured impacts (docs/controllers.md, "A
// worked example"), as a plugin: the paddle moves as A sin(psi), and each
// measured impact retunes the frequency by the phase error at that impact, so
// that the impacts come to happen at the target phase.
#include <algorithm>
#include <cmath>

#include <wiper/controller.hpp>

class PhaseLockedSinusoid {
 public:
  static constexpr const char* name = "phase_locked_sinusoid";
  static constexpr unsigned plants = wiper::sdk::kBall;
  static constexpr wiper::sdk::Parameter parameters[] = {
      // name, unit, default, min, max, meaning
      {"amplitude_m", "m", 0.0294, 0.0, 0.5, "amplitude A of the paddle's sinusoid"},
      {"omega_radps", "rad/s", 20.0, 0.1, 1000.0, "nominal angular frequency"},
      {"target_phase_rad", "rad", 0.0, -3.2, 3.2, "the phase at which impacts should happen"},
      {"gain", "1/s", 2.0, 0.0, 100.0, "frequency change per radian of phase error"},
  };

  explicit PhaseLockedSinusoid(const wiper::sdk::Parameters& p)
      : amplitude_(p.get("amplitude_m")),
        omega0_(p.get("omega_radps")),
        target_(p.get("target_phase_rad")),
        gain_(p.get("gain")) {}

  void reset(const wiper::sdk::PlantConstants& plant, double t0_s) {
    plant_ = plant;
    t_ = t0_s;
    psi_ = 0.0;
    omega_ = omega0_;
  }

  void on_impact(const wiper::sdk::Impact& impact) {
    // The phase at the detection, extrapolated from the last tick.
    const double error = std::remainder(psi_ + omega_ * (impact.t_s - t_) - target_, 2.0 * M_PI);
    omega_ = std::clamp(omega0_ - gain_ * error, 0.9 * omega0_, 1.1 * omega0_);
  }

  wiper::sdk::Command on_tick(const wiper::sdk::Arms& arms) {
    psi_ += omega_ * (arms.t_s - t_);  // the phase integrates the frequency: no jump
    t_ = arms.t_s;
    wiper::sdk::Command command{};
    const double s = amplitude_ * std::sin(psi_);
    command.position[0] = std::clamp(s, plant_.arm_min[0], plant_.arm_max[0]);  // never beyond the range
    command.velocity[0] = amplitude_ * omega_ * std::cos(psi_);
    command.acceleration[0] = -amplitude_ * omega_ * omega_ * std::sin(psi_);
    return command;
  }

 private:
  double amplitude_, omega0_, target_, gain_;
  wiper::sdk::PlantConstants plant_{};
  double t_ = 0, psi_ = 0, omega_ = 0;
};

WIPER_CONTROLLER_PLUGIN(PhaseLockedSinusoid)

// sinusoidal: the sensorless sinusoidal actuation, on every plant. It ignores
// impacts; the time t is the run's (plant) time.
//
//   inputs      none but the time (ArmMeasurement.t_s); impacts are ignored
//   outputs     each arm's setpoint: the sinusoid's position, rate and
//               acceleration, clamped to the arm's range
//   constants   estimated e, g, theta (Wiper) of PlantConstants
//   parameters  amplitude_m [m]       ball and square wedge: A
//               amplitude_deg [deg]   Wiper: A of (6.62)
//               omega_radps [rad/s]   omega
//               n [-]                 ball and square wedge: the period-n orbit
//                                     that phase_rad = impact_at_t0 aims at
//               m [-]                 Wiper: the period-one orbit (n = 2m - 1) of (6.58)
//               phase_rad [rad]       a phase offset phi0, or impact_at_t0: phi0 is
//                                     chosen so that the orbit's (right) impact
//                                     phase falls at the reset time t0
//               phase_shift_rad [rad] square wedge: Phi* of (7.1), the left edge's lag
//               phase_right_deg,      Wiper: the impact phases omega t* of another
//               phase_left_deg [deg]  orbit, e.g. a period-two's (6.53) as
//                                     `wiper analytic fixed-point --n 2 --m 1`
//                                     prints them; both or neither (then (6.58))
//
// Equations:
//   ball (3.7):          s(t) = A sin(omega t + phi0); impact_at_t0 uses the period-n
//                        orbit's phase cos(phi*) = n pi (1-e) / ((1+e) Gamma),
//                        Gamma = A omega^2 / g (3.17), decelerating branch (3.19)
//   square wedge (7.1):  each edge an independent ball under g / sqrt(2) (Section 5.2):
//                        s_0(t) = A sin(omega t + phi0), s_1(t) = A sin(omega t + phi0 - Phi*),
//                        so that the left edge's impacts lag by Phi* / omega
//   Wiper (6.62):        intrinsic, right mu_r = A (sin(omega t + phi0) - sin(phi_r)),
//                        left mu_l = -A (sin(omega t + phi0) - sin(phi_l)), with (6.58)
//                        phi_r = arccos((1-e)/(1+e) 2 alpha / (A (2m-1) pi)), alpha = tan(theta),
//                        and phi_l = phi_r + (2m-1) pi: mu = 0 at each impact of the
//                        period-one orbit, the edge decelerating into the wedge
// reset() refuses (ParameterError) an amplitude below the orbit's minimum when
// impact_at_t0 or the Wiper phase needs the orbit (arccos argument above 1).
#include <cmath>

#include "controllers/builtins.h"
#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::controllers {

namespace {

struct Wave {
  double amplitude = 0, phase = 0, offset = 0, sign = 1;
};

class SinusoidalController final : public Controller {
 public:
  explicit SinusoidalController(const ParameterValues& values)
      : amplitude_m_(values.number("amplitude_m")),
        amplitude_rad_(deg_to_rad(values.number("amplitude_deg"))),
        omega_(values.number("omega_radps")),
        n_(static_cast<int>(values.number("n"))),
        m_(static_cast<int>(values.number("m"))),
        phase_(values.number("phase_rad")),
        impact_at_t0_(values.symbol("phase_rad") == "impact_at_t0"),
        phase_shift_(values.number("phase_shift_rad")),
        orbit_phase_right_(deg_to_rad(values.number("phase_right_deg"))),
        orbit_phase_left_(deg_to_rad(values.number("phase_left_deg"))) {}

  void reset(const PlantConstants& constants, double t0_s) override {
    constants_ = constants;
    switch (constants.kind) {
      case PlantKind::kBall: reset_ball(constants.g_mps2, t0_s, 1); break;
      case PlantKind::kSquareWedge: reset_ball(constants.g_mps2 / std::sqrt(2.0), t0_s, 2); break;
      case PlantKind::kWiper: reset_wiper(t0_s); break;
    }
  }

  void on_impact(const ImpactEvent&) override {}  // sensorless

  ArmCommand on_tick(const ArmMeasurement& arms) override {
    ArmCommand command;
    const double w = omega_;
    for (int i = 0; i < constants_.arm_count && i < kMaxArms; ++i) {
      const Wave& wave = waves_[i];
      const double phase = w * arms.t_s + wave.phase;
      command.arms[i] = {wave.sign * wave.amplitude * (std::sin(phase) - wave.offset),
                         wave.sign * wave.amplitude * w * std::cos(phase),
                         -wave.sign * wave.amplitude * w * w * std::sin(phase)};
    }
    return clamp_to_range(command, constants_);
  }

 private:
  double amplitude_m_, amplitude_rad_, omega_;
  int n_, m_;
  double phase_;
  bool impact_at_t0_;
  double phase_shift_;
  double orbit_phase_right_, orbit_phase_left_;  // NaN: the period-one phases of (6.58)
  PlantConstants constants_;
  Wave waves_[kMaxArms];

  static double orbit_phase(const std::string& parameter, double value, const std::string& unit,
                            double cosine) {
    if (!(cosine <= 1.0))
      throw ParameterError("sinusoidal." + parameter, format_number(value) + " " + unit,
                           "an amplitude above the orbit's minimum",
                           "the arccos argument of the orbit's phase is " + format_number(cosine));
    return std::acos(cosine);
  }

  void reset_ball(double g, double t0_s, int arms) {
    double phi0 = phase_;
    if (impact_at_t0_) {
      const double e = constants_.restitution;
      const double gamma = amplitude_m_ * omega_ * omega_ / g;
      const double cosine = n_ * kPi * (1.0 - e) / ((1.0 + e) * gamma);  // (3.17)
      phi0 = orbit_phase("amplitude_m", amplitude_m_, "m", cosine) - omega_ * t0_s;
    }
    waves_[0] = {amplitude_m_, phi0, 0.0, 1.0};
    if (arms > 1) waves_[1] = {amplitude_m_, phi0 - phase_shift_, 0.0, 1.0};  // (7.1)
  }

  void reset_wiper(double t0_s) {
    double phi_r = orbit_phase_right_, phi_l = orbit_phase_left_;
    if (std::isnan(phi_r)) {
      const double e = constants_.restitution, alpha = std::tan(constants_.theta_rad);
      const double eta = 2.0 * m_ - 1.0;
      const double cosine =
          (1.0 - e) / (1.0 + e) * 2.0 * alpha / (amplitude_rad_ * eta * kPi);  // (6.58)
      phi_r = orbit_phase("amplitude_deg", rad_to_deg(amplitude_rad_), "deg", cosine);
      phi_l = phi_r + eta * kPi;
    }
    const double phi0 = impact_at_t0_ ? phi_r - omega_ * t0_s : phase_;
    waves_[0] = {amplitude_rad_, phi0, std::sin(phi_r), 1.0};   // (6.62), right
    waves_[1] = {amplitude_rad_, phi0, std::sin(phi_l), -1.0};  // (6.62), left, intrinsic
  }
};

void require_integer(const ParameterValues& values, const std::string& name) {
  const double value = values.number(name);
  if (value != std::floor(value))
    throw ParameterError("sinusoidal." + name, format_number(value), "an integer");
}

}  // namespace

void register_sinusoidal(ControllerRegistry& registry) {
  ControllerInfo info;
  info.name = "sinusoidal";
  info.summary = "sensorless sinusoidal actuation: ball (3.7), square wedge (7.1), Wiper (6.62) "
                 "with (6.58)";
  info.plants = {PlantKind::kBall, PlantKind::kSquareWedge, PlantKind::kWiper};
  info.parameters = {
      {"amplitude_m", "m", 0.2, 0.0, 2.0, "ball and square wedge: the amplitude A of (3.7)"},
      {"amplitude_deg", "deg", 9.0, 0.0, 45.0, "Wiper: the amplitude A of (6.62)"},
      {"omega_radps", "rad/s", 2.0 * kPi, 0.01, 200.0, "the angular frequency omega"},
      {"n", "", 1.0, 1.0, 50.0, "ball and square wedge: the period-n orbit of impact_at_t0"},
      {"m", "", 1.0, 1.0, 20.0, "Wiper: the period-one orbit n = 2m - 1 of (6.58)"},
      {"phase_rad", "rad", 0.0, -2.0 * kPi, 2.0 * kPi,
       "phase offset phi0, or impact_at_t0: the orbit's impact phase at the reset time",
       {"impact_at_t0"}},
      {"phase_shift_rad", "rad", kPi, 0.0, 2.0 * kPi,
       "square wedge: Phi* of (7.1), the left edge's phase lag"},
      {"phase_right_deg", "deg", NAN, -360.0, 360.0,
       "Wiper: the right impact phase of another orbit (6.53); default: period-one (6.58)"},
      {"phase_left_deg", "deg", NAN, -360.0, 360.0,
       "Wiper: the left impact phase of another orbit (6.53); with phase_right_deg"}};
  info.create = [](const ParameterValues& values, const ReferenceSchedule&) {
    require_integer(values, "n");
    require_integer(values, "m");
    if (std::isnan(values.number("phase_right_deg")) != std::isnan(values.number("phase_left_deg")))
      throw ParameterError("sinusoidal.phase_right_deg", "one of the two phases",
                           "both phase_right_deg and phase_left_deg, or neither",
                           "an orbit has an impact phase on each arm");
    return std::make_unique<SinusoidalController>(values);
  };
  registry.add(std::move(info));
}

}  // namespace wiper::controllers

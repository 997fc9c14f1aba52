#pragma once
// Fig. 7.1 on the rotational map: wiper_feedback (Chapter 7) drives the
// WiperMapPlant through the ideal impact sensor, tracking the reference flight
// times pi/omega until impact 50, then 0.9/1.1 of it until 90, then 0.8/1.2
// (ReferenceSchedule::figure_7_1). The puck starts on the period-one orbit of
// the open-loop sinusoid (6.62); the loop closes after open_loop_impacts.
//
//   inputs   Figure71Options (the thesis's values by default: theta = 40 deg,
//            A = 9 deg, omega = 1.1 pi rad/s, kappa_fb = 0.4, e = 0.7,
//            g = 9.81 sin 15 deg)
//   outputs  per measured impact k (from 1): its time, arm, the measured
//            flight t[k] - t[k-1] (k >= 2) and the reference flight; per
//            schedule segment the mean and RMS of the flight-time error over
//            its last half; the impact acceleration S_ddot = R mu_ddot/alpha
//            (scaled, m/s^2) measured at the true impacts of the closed-loop
//            period-one stretch, against gamma_dyn (4.21)

#include <string>
#include <vector>

#include "core/units.h"
#include "closed_loop/closed_loop.h"

namespace wiper::figures {

struct Figure71Options {
  double theta_deg = 40.0;
  double amplitude_deg = 9.0;
  bool gamma_dyn_amplitude = false;  // amplitude_deg = gamma_dyn instead
  double omega_radps = 1.1 * kPi;
  double kappa_fb = 0.4;
  double restitution = 0.7;          // the controller's estimate, and the plant's...
  double plant_restitution = -1.0;   // ...unless this is in [0, 1]
  double g_mps2 = 9.81 * 0.25881904510252074;  // 9.81 sin(15 deg)
  int impacts = 130;                 // measured impacts to run
  int open_loop_impacts = 10;
  double sync_tolerance_s = 0.04;    // wiper_feedback's window around each predicted impact
  bool pattern_feedforward = false;  // wiper_feedback's option (S_dot*, R* of the pattern)
  double start_Vn_scale = 1.0;       // 1: the puck starts exactly on the orbit
  double tick_s = 1e-3;
};

struct Figure71Point {
  int k = 0;
  int arm = 0;
  double t_s = 0;
  double flight_s = 0;     // t[k] - t[k-1]; NaN for k = 1
  double reference_s = 0;  // flight_time_s(k) of the schedule
};

struct Figure71Segment {
  int first_impact = 0, last_impact = 0;  // the segment's impacts in this run
  std::vector<double> pattern_s;          // its reference flights
  int samples = 0;                        // flights in its last half
  double mean_error_s = 0, rms_error_s = 0;  // measured - reference, over the last half
  // The same RMS without the segment's last flight, which (7.6) already plans
  // for the next segment's reference (t_rho[k+2], t_rho[k+3]).
  double steady_rms_error_s = 0;
};

struct Figure71Result {
  closed_loop::RunOutcome outcome = closed_loop::RunOutcome::kCompleted;
  std::string reason;
  double amplitude_deg = 0;               // the amplitude used (gamma_dyn resolved)
  double gamma_dyn_mps2 = 0;              // (4.21), scaled as S_ddot
  double predicted_acceleration_mps2 = 0; // S_ddot* of the period-one orbit at that amplitude
  double impact_acceleration_mps2 = 0;    // measured: mean over the period-one segment's last half
  double max_abs_impact_angle_rad = 0;    // |mu| at the closed-loop impacts (0 aimed, (7.4))
  int controller_fallbacks = 0;
  std::vector<Figure71Point> points;
  std::vector<Figure71Segment> segments;
};

Figure71Result run_figure_7_1(const Figure71Options& options);

// The experiment as quoted (A = options.amplitude_deg) and with the gamma_dyn amplitude.
struct Figure71Comparison {
  Figure71Result quoted, gamma_dyn;
};
Figure71Comparison run_figure_7_1_both(const Figure71Options& options);

}  // namespace wiper::figures

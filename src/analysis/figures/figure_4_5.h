#pragma once
// Fig. 4.5's data: the variability of the blind laws under observer noise.
//
// For each law and noise level eps_nl, the exact ball (e = 0.7 in the plant and
// in the controller, g = 9.81) is juggled on the period-one reference
// (s, v) = (0, g/2) (one impact per second) through an ideal impact sensor, the
// observer's estimate multiplied by 1 + nu eps_nl (4.24). The first
// `transient_impacts` are dropped; over the next `measured_impacts` the sample
// standard deviation of v[k] / v* (and of g s[k] / v*^2) is computed; each row
// averages it over `seeds` noise seeds.
//
// Laws: the blind mirror law (4.16) with kappa1, and the piecewise quadratic
// law (4.15) with gamma = 0, gamma_stat (4.20) and gamma_dyn (4.21).
// The thesis (Section 4.3.2): gamma_dyn nearly zero variance, gamma = 0
// intermediate, the mirror law and gamma_stat about twice as variable.

#include <cstdint>
#include <string>
#include <vector>

namespace wiper::figures {

enum class Figure45Law { kBlindMirror, kGammaZero, kGammaStat, kGammaDyn };
const char* to_string(Figure45Law law);  // "blind_mirror", "gamma_0", "gamma_stat", "gamma_dyn"

struct Figure45Options {
  std::vector<double> noise_levels = {0.005, 0.01, 0.02, 0.03, 0.05, 0.075, 0.1, 0.125, 0.15, 0.175, 0.2};
  std::vector<Figure45Law> laws = {Figure45Law::kBlindMirror, Figure45Law::kGammaZero,
                                   Figure45Law::kGammaStat, Figure45Law::kGammaDyn};
  int seeds = 5;                 // noise seeds first_seed, first_seed + 1, ...
  std::uint64_t first_seed = 1;
  int transient_impacts = 20;
  int measured_impacts = 100;
  double g_mps2 = 9.81;
  double restitution = 0.7;      // plant and controller
  double kappa1 = 0.025;         // the blind mirror law's gain [s^2/m^2]
  double tick_s = 1e-3;          // control period
  double paddle_range_m = 5.0;   // +- range of the paddle: the quadratics start far below
  void validate() const;         // ParameterError
};

struct Figure45Row {
  Figure45Law law = Figure45Law::kGammaDyn;
  double noise_level = 0;
  double std_velocity = 0;         // mean over seeds of std(v[k] / v*)
  double std_velocity_spread = 0;  // the standard deviation of that std across seeds
  double std_position = 0;         // mean over seeds of std(g s[k] / v*^2)
  int seeds = 0;                   // runs that completed and were averaged (none: the stds are NaN)
  int failed_runs = 0;             // runs lost or faulted (not averaged)
};

// One row per (law, noise level), laws outer, in the options' order.
std::vector<Figure45Row> figure_4_5(const Figure45Options& options = {});

// The std of v[k]/v* (and g s/v*^2) of one run; false if the run did not
// complete its impacts.
struct Figure45Sample {
  double std_velocity = 0, std_position = 0;
};
bool figure_4_5_run(const Figure45Options& options, Figure45Law law, double noise_level,
                    std::uint64_t seed, Figure45Sample& sample);

}  // namespace wiper::figures

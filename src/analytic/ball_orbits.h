#pragma once
// Period-n orbits of the sinusoidally actuated ball s(t) = A sin(omega t) (3.7)
// (Holmes 1982): one impact every n periods, at the same phase phi* and with the
// same post-impact velocity v*. Closed forms for their existence and stability
// windows ((3.17), (3.19), (4.20)), the linearisation (4.1), and the numerical
// counterparts (finite-difference Jacobians of the exact model and of the
// small-amplitude map, and their period-doubling edges) that check them.
//
// Coordinates of every Jacobian here are those of (4.1): x = ((omega/g) dv,
// omega dt), the deviations of the post-impact velocity and of the impact time
// from the orbit, scaled so that both are dimensionless.

#include <Eigen/Dense>

#include "analytic/ball_model.h"

namespace wiper::analytic {

// Gamma = A omega^2 / g: the paddle's peak acceleration in units of g.
double ball_gamma(const BallModel& model, double amplitude_m, double omega_radps);
// The amplitude that gives `gamma` at `omega_radps`.
double ball_amplitude_m(const BallModel& model, double gamma, double omega_radps);

// Existence: Gamma >= n pi (1 - e)/(1 + e) (at equality the orbit grazes, phi* = 0).
double existence_gamma(const BallModel& model, int n);
// (3.17): the exact model's period-doubling edge,
// sqrt((n pi (1-e)/(1+e))^2 + (2 (1+e^2)/(1+e)^2)^2).
double exact_stability_limit_gamma(const BallModel& model, int n);
// The small-amplitude map's edge, sqrt((n pi (1-e)/(1+e))^2 + 1) (the "+1" of (6.43)).
double map_stability_limit_gamma(const BallModel& model, int n);

// (3.19): the paddle acceleration at impact that makes the orbit stable (exact
// model), lower < sddot(t*) < upper = 0.
struct AccelerationWindow {
  double lower_mps2 = 0;
  double upper_mps2 = 0;
};
AccelerationWindow stable_impact_acceleration(const BallModel& model);
// (4.20): gamma_stat, the window's midpoint -(1 + e^2)/(1 + e)^2 g.
double gamma_stat_mps2(const BallModel& model);

struct BallOrbit {
  int period = 1;                     // n
  double gamma = 0;                   // A omega^2 / g
  double phase_rad = 0;               // phi* in [0, pi/2]: the decelerating branch
  double velocity_mps = 0;            // v* = n pi g / omega
  double flight_time_s = 0;           // 2 n pi / omega
  double impact_acceleration_mps2 = 0;  // sddot(t*) = -A omega^2 sin(phi*)
  BallState fixed_point;              // t = phi*/omega, s = A sin(phi*), v = v*
};
// cos(phi*) = n pi (1 - e)/((1 + e) Gamma), sin(phi*) >= 0 (the stable-candidate
// branch; its mirror sin(phi*) < 0 is always unstable). Throws ParameterError
// naming the amplitude when Gamma is below existence_gamma.
BallOrbit period_n_orbit(const BallModel& model, double amplitude_m, double omega_radps, int n);

// (4.1): x[k+1] = A~ x[k] + B~ (C~ x[k]), with C~ x[k] = omega dt[k+1], and
// A_BB = A~ + B~ C~ (3.16). kPrinted reproduces the thesis, whose A~ and C~
// have the (1, 1+e) entries swapped (determinant e^2 (1 + e), misprint 1 of
// the theory notes); kCorrected is A~ = [[e^2, 0], [1+e, 1]], C~ = (1+e, 1),
// which re-derivation and finite differences give (determinant e^2).
enum class Eq41Form { kPrinted, kCorrected };
struct BallLinearization {
  Eigen::Matrix2d a_tilde;
  Eigen::Vector2d b_tilde;     // (-(1+e) Gamma sin(phi*), 0): the scaled impact acceleration
  Eigen::RowVector2d c_tilde;
  Eigen::Matrix2d a_bb() const { return a_tilde + b_tilde * c_tilde; }
};
BallLinearization ball_linearization(const BallModel& model, double amplitude_m,
                                     double omega_radps, int n, Eq41Form form);

enum class BallDynamics { kExact, kSmallAmplitudeMap };

// The Jacobian of one step of `dynamics` at the period-n fixed point, by central
// differences of step `scaled_step` in both coordinates of (4.1). Throws
// std::domain_error if a perturbed step is not an impact.
Eigen::Matrix2d finite_difference_jacobian(const BallModel& model, double amplitude_m,
                                           double omega_radps, int n, BallDynamics dynamics,
                                           double scaled_step = 1e-5);

// The eigenvalues of a 2x2 Jacobian, and whether a real one lies below -1
// (the orbit has lost stability through a period doubling).
Eigen::Vector2cd jacobian_eigenvalues(const Eigen::Matrix2d& jacobian);
bool beyond_period_doubling(const Eigen::Matrix2d& jacobian);

// The upper edge of the stable window found numerically: bisection on Gamma (at
// `omega_radps`) for the first Gamma above existence where an eigenvalue of the
// finite-difference Jacobian crosses -1. Converges to relative_tolerance.
double numeric_period_doubling_gamma(const BallModel& model, int n, BallDynamics dynamics,
                                     double omega_radps, double relative_tolerance = 1e-10);

}  // namespace wiper::analytic

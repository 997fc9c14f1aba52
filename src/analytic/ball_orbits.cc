#include "analytic/ball_orbits.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "analytic/ball_exact.h"
#include "analytic/ball_map.h"
#include "analytic/motion.h"
#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::analytic {

namespace {

void require_period(int n) {
  require_in_range("n", static_cast<double>(n), 1.0, std::numeric_limits<double>::infinity(),
                   Bound::kClosed, Bound::kOpen);
}

// n pi (1 - e)/(1 + e): Gamma cos(phi*) at every period-n orbit.
double existence_term(const BallModel& model, int n) {
  const double e = model.restitution;
  return static_cast<double>(n) * kPi * (1.0 - e) / (1.0 + e);
}

}  // namespace

double ball_gamma(const BallModel& model, double amplitude_m, double omega_radps) {
  return amplitude_m * omega_radps * omega_radps / model.g_mps2;
}

double ball_amplitude_m(const BallModel& model, double gamma, double omega_radps) {
  return gamma * model.g_mps2 / (omega_radps * omega_radps);
}

double existence_gamma(const BallModel& model, int n) {
  model.validate();
  require_period(n);
  return existence_term(model, n);
}

double exact_stability_limit_gamma(const BallModel& model, int n) {
  const double e = model.restitution;
  const double c = existence_gamma(model, n);
  const double s = 2.0 * (1.0 + e * e) / ((1.0 + e) * (1.0 + e));  // (3.17)
  return std::hypot(c, s);
}

double map_stability_limit_gamma(const BallModel& model, int n) {
  return std::hypot(existence_gamma(model, n), 1.0);
}

AccelerationWindow stable_impact_acceleration(const BallModel& model) {
  model.validate();
  const double e = model.restitution;
  return {-2.0 * (1.0 + e * e) / ((1.0 + e) * (1.0 + e)) * model.g_mps2, 0.0};  // (3.19)
}

double gamma_stat_mps2(const BallModel& model) {
  const AccelerationWindow window = stable_impact_acceleration(model);
  return 0.5 * (window.lower_mps2 + window.upper_mps2);  // (4.20)
}

BallOrbit period_n_orbit(const BallModel& model, double amplitude_m, double omega_radps,
                         int n) {
  model.validate();
  require_period(n);
  require_positive("amplitude_m", amplitude_m, "m");
  require_positive("omega_radps", omega_radps, "rad/s");
  const double gamma = ball_gamma(model, amplitude_m, omega_radps);
  const double gamma_min = existence_term(model, n);
  if (gamma < gamma_min) {
    throw ParameterError(
        "amplitude_m", format_number(amplitude_m) + " m",
        ">= " + format_number(ball_amplitude_m(model, gamma_min, omega_radps)) + " m",
        "a period-" + std::to_string(n) +
            " orbit needs Gamma = A omega^2 / g >= n pi (1-e)/(1+e) = " + format_number(gamma_min) +
            "; here Gamma = " + format_number(gamma));
  }
  BallOrbit orbit;
  orbit.period = n;
  orbit.gamma = gamma;
  const double cosine = std::clamp(gamma_min / gamma, 0.0, 1.0);
  orbit.phase_rad = std::acos(cosine);  // in [0, pi/2]: sin(phi*) >= 0, decelerating
  orbit.flight_time_s = 2.0 * static_cast<double>(n) * kPi / omega_radps;
  orbit.velocity_mps = 0.5 * model.g_mps2 * orbit.flight_time_s;  // (3.8): v* = n pi g / omega
  const double sine = std::sin(orbit.phase_rad);
  orbit.impact_acceleration_mps2 = -amplitude_m * omega_radps * omega_radps * sine;
  orbit.fixed_point = {orbit.phase_rad / omega_radps, amplitude_m * sine, orbit.velocity_mps};
  return orbit;
}

BallLinearization ball_linearization(const BallModel& model, double amplitude_m,
                                     double omega_radps, int n, Eq41Form form) {
  const BallOrbit orbit = period_n_orbit(model, amplitude_m, omega_radps, n);
  const double e = model.restitution;
  const double cosine = existence_term(model, n) / orbit.gamma;
  BallLinearization linear;
  // B~ as printed: the impact acceleration sddot(t*) / g, times (1 + e).
  linear.b_tilde << -(1.0 + e) * orbit.gamma * std::sqrt(std::max(0.0, 1.0 - cosine * cosine)),
      0.0;
  if (form == Eq41Form::kPrinted) {
    linear.a_tilde << e * e, 0.0, 1.0, 1.0 + e;
    linear.c_tilde << 1.0, 1.0 + e;
  } else {
    // (3.14)-(3.15) re-derived: omega dt[k+1] = (1+e) (omega/g) dv[k] + omega dt[k],
    // (omega/g) dv[k+1] = e^2 (omega/g) dv[k] + (1+e) sddot*/g omega dt[k+1].
    linear.a_tilde << e * e, 0.0, 1.0 + e, 1.0;
    linear.c_tilde << 1.0 + e, 1.0;
  }
  return linear;
}

Eigen::Matrix2d finite_difference_jacobian(const BallModel& model, double amplitude_m,
                                           double omega_radps, int n, BallDynamics dynamics,
                                           double scaled_step) {
  require_positive("scaled_step", scaled_step);
  const BallOrbit orbit = period_n_orbit(model, amplitude_m, omega_radps, n);
  const SinusoidalMotion paddle(amplitude_m, omega_radps);
  const double g = model.g_mps2, w = omega_radps;
  const BallState& star = orbit.fixed_point;
  // The image of the perturbed orbit, in the scaled coordinates of (4.1). The
  // perturbed ball starts on the paddle: s[k] follows t[k].
  const auto image = [&](const Eigen::Vector2d& x) {
    const double t = star.t_s + x(1) / w;
    const BallState state{t, paddle.at(t).position, star.v_mps + x(0) * g / w};
    const BallStep step = dynamics == BallDynamics::kExact
                              ? step_ball_exact(model, paddle, state)
                              : step_ball_map(model, paddle, state);
    if (step.event != BallEvent::kImpact) {
      throw std::domain_error(std::string("ball Jacobian: a perturbed step ended in ") +
                              to_string(step.event) + " instead of an impact");
    }
    return Eigen::Vector2d(w / g * (step.next.v_mps - star.v_mps),
                           w * (step.next.t_s - star.t_s - orbit.flight_time_s));
  };
  Eigen::Matrix2d jacobian;
  for (int j = 0; j < 2; ++j) {
    const Eigen::Vector2d delta = scaled_step * Eigen::Vector2d::Unit(j);
    jacobian.col(j) = (image(delta) - image(-delta)) / (2.0 * scaled_step);
  }
  return jacobian;
}

Eigen::Vector2cd jacobian_eigenvalues(const Eigen::Matrix2d& jacobian) {
  return Eigen::EigenSolver<Eigen::Matrix2d>(jacobian, false).eigenvalues();
}

bool beyond_period_doubling(const Eigen::Matrix2d& jacobian) {
  const Eigen::Vector2cd lambda = jacobian_eigenvalues(jacobian);
  for (int i = 0; i < 2; ++i) {
    if (lambda(i).imag() == 0.0 && lambda(i).real() < -1.0) return true;
  }
  return false;
}

double numeric_period_doubling_gamma(const BallModel& model, int n, BallDynamics dynamics,
                                     double omega_radps, double relative_tolerance) {
  require_positive("relative_tolerance", relative_tolerance);
  const double gamma_min = existence_gamma(model, n);
  const auto unstable = [&](double gamma) {
    const double amplitude_m = ball_amplitude_m(model, gamma, omega_radps);
    return beyond_period_doubling(
        finite_difference_jacobian(model, amplitude_m, omega_radps, n, dynamics));
  };
  // Just above existence the orbit barely decelerates the ball: eigenvalues
  // near e^2 (or e) and 1, not beyond -1. Walk up until it is, then bisect.
  double lo = gamma_min + 1e-6 * std::max(1.0, gamma_min);
  if (unstable(lo)) {
    throw std::domain_error("ball period doubling: unstable already at existence");
  }
  double hi = lo;
  for (int i = 0;; ++i) {
    if (i == 64) throw std::domain_error("ball period doubling: no edge found");
    const double next = hi * 1.25 + 0.05;
    if (unstable(next)) {
      hi = next;
      break;
    }
    lo = hi = next;
  }
  while (hi - lo > relative_tolerance * hi) {
    const double mid = 0.5 * (lo + hi);
    (unstable(mid) ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace wiper::analytic

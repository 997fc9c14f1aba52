#include "analytic/closed_form_jacobians.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "analytic/jacobian.h"
#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::analytic {

namespace {

void require_alpha(double alpha) { require_positive("alpha", alpha); }

// The rotational forms divide by 1 - e (mu_11, Gamma', beta).
void require_inelastic(double e) {
  require_in_range("e", e, 0.0, 1.0, Bound::kClosed, Bound::kOpen);
}

// sqrt(((1+e)/(1-e) A pi^2)^2 - c^2): (1+e)/(1-e) A pi^2 sin(phi*), where c is
// the same expression times cos(phi*) (6.58); below the minimum amplitude
// cos(phi*) > 1 and there is no orbit.
double amplitude_root(double e, double amplitude_rad, double c, const char* equation) {
  require_inelastic(e);
  require_positive("amplitude_rad", amplitude_rad, "rad");
  const double scaled = (1.0 + e) / (1.0 - e) * amplitude_rad * kPi * kPi;
  if (scaled < c)
    throw ParameterError("amplitude_rad", format_number(amplitude_rad),
                         ">= " + format_number(amplitude_rad * c / scaled),
                         std::string("below the physical minimum: the root of ") + equation +
                             " is imaginary");
  return std::sqrt(scaled * scaled - c * c);
}

}  // namespace

const char* to_string(EquationForm form) {
  return form == EquationForm::kPrinted ? "printed" : "corrected";
}

Eigen::Matrix3d linear_period_one_jacobian(double alpha) {
  require_alpha(alpha);
  const double a2 = alpha * alpha, p = 1.0 + a2, d = p * p;
  Eigen::Matrix3d M;  // (6.13)
  M << (1.0 - 4.0 * a2 - a2 * a2) / d, 4.0 * a2 / d, -2.0 / p,
       2.0 * (a2 - 1.0) / d, (a2 - 1.0) * (a2 - 1.0) / d, 2.0 / p,
       2.0 * a2 * (1.0 - a2) / d, 4.0 * a2 * a2 / d, (1.0 - a2) / p;
  return M;
}

std::array<std::complex<double>, 3> linear_period_one_eigenvalues(double alpha) {
  require_alpha(alpha);
  const double a2 = alpha * alpha, d = (1.0 + a2) * (1.0 + a2);
  // (6.14): the root is imaginary for alpha < 1, hence the complex square root.
  const std::complex<double> root =
      2.0 * alpha * std::sqrt(std::complex<double>((a2 - 1.0) * (a2 + 3.0), 0.0));
  const double real = (1.0 - 4.0 * a2 - a2 * a2) / d;
  return {std::complex<double>(1.0, 0.0), real + root / d, real - root / d};
}

Eigen::Matrix3d linear_period_two_step_jacobian(double alpha, double tau, EquationForm form) {
  require_alpha(alpha);
  require_positive("tau", tau);
  const double a2 = alpha * alpha;
  if (std::abs(a2 - 1.0) < 1e-12)
    throw ParameterError("alpha", format_number(alpha), "alpha != 1",
                         "chi_i of (6.36) divides by 1 - alpha^2");
  const double p = 1.0 + a2, d = p * p, s = std::sqrt(tau);
  const double chi = (1.0 - tau) / (1.0 - a2);  // (6.36)
  Eigen::Matrix3d M;
  // Row 1 is right as printed.
  M.row(0) << (1.0 - 4.0 * a2 - a2 * a2 + 4.0 * a2 * chi) / d, 2.0 * a2 * (1.0 + tau) / d,
      -2.0 * s / p;
  if (form == EquationForm::kPrinted) {
    // As printed: row 2 has alpha^4 + 1 - 2 alpha^2 where the map gives
    // alpha^4 + 1 - 2 alpha^2 tau (and 1/sqrt(tau) for sqrt(tau)); row 3 has
    // the chi terms with the wrong signs.
    const double w = a2 * a2 + 1.0 - 2.0 * a2;
    M.row(1) << w / (2.0 * (a2 - 1.0) * d), w / d, 2.0 / (p * s);
    M.row(2) << 2.0 * a2 * (1.0 - a2 + p * chi + 2.0 * a2 * chi * chi) / (d * s),
        2.0 * a2 * a2 * (1.0 + tau) * (1.0 + chi) / (d * s), (1.0 - a2 - 2.0 * a2 * chi) / p;
    return M;
  }
  // Re-derived: with q = 1 - alpha^2 + 2 alpha^2 chi (= (alpha^4 + 1 - 2 alpha^2
  // tau)/(1 - alpha^2)), rows 2 and 3 follow from d|Vn^-| and the energy
  // balance of the flight; at tau = 1 they reduce to (6.13), as footnote 2 says.
  const double q = 1.0 - a2 + 2.0 * a2 * chi;
  M.row(1) << -2.0 * q / d, (1.0 - a2) * q / d, 2.0 * s / p;
  M.row(2) << 2.0 * a2 * (1.0 - chi) * q / (d * s),
      2.0 * a2 * a2 * (1.0 - chi) * (1.0 + tau) / (d * s), q / p;
  return M;
}

Eigen::Matrix3d linear_period_two_jacobian(double alpha, double tau1, EquationForm form) {
  return linear_period_two_step_jacobian(alpha, 1.0 / tau1, form) *
         linear_period_two_step_jacobian(alpha, tau1, form);
}

double rotational_gamma_prime(double alpha, double e, double amplitude_rad, int m) {
  require_alpha(alpha);
  OrbitLabel{2 * m - 1, m}.validate();
  return amplitude_root(e, amplitude_rad, 2.0 * kPi * alpha / (2 * m - 1), "Gamma' (6.64)");
}

Eigen::Matrix4d rotational_period_one_jacobian(double alpha, double e, double amplitude_rad,
                                               int m, EquationForm form) {
  const double G = rotational_gamma_prime(alpha, e, amplitude_rad, m);
  const double a2 = alpha * alpha, p = 1.0 + a2, d = p * p, k = 2 * m - 1;
  const double ratio = (1.0 - e) / (1.0 + e);
  const double mu11 = ratio * 4.0 * a2 / p;
  const double mu21 = (1.0 - e) * (-k * G / (alpha * p) + 2.0 * (1.0 - a2) / (k * p));
  const double mu22 = (1.0 - e) * ((1.0 - a2) * k * k * G / (2.0 * alpha * p) + 4.0 * a2 / p);
  // (1,4): the edge's rotation at the delayed impact, -2 alpha Vn* mu_dot* / g;
  // the print has (-1-e)/(1+e) for -(1-e)/(1+e).
  const double m14 = form == EquationForm::kPrinted ? (-1.0 - e) / (1.0 + e) * 2.0 * p
                                                    : -ratio * 2.0 * p;
  Eigen::Matrix4d M;  // (6.64)
  M << (1.0 - 4.0 * a2 - a2 * a2) / d - 2.0 * mu11, 4.0 * a2 / d - (a2 - 1.0) * mu11,
       -4.0 * a2 / (k * d) - 2.0 / k * mu11, m14,
       2.0 * e * (a2 - 1.0) / d + k * mu21, e * (a2 - 1.0) * (a2 - 1.0) / d + mu22,
       4.0 * e * a2 / (k * d) + mu21, -(1.0 - e) * p * k * k * G / (4.0 * a2 * alpha),
       k * (1.0 - a2) / p, 2.0 * k * a2 / p, (1.0 - a2) / p, 0.0,
       4.0 * a2 / d, 2.0 * a2 * (a2 - 1.0) / d, 4.0 * a2 / (k * d), 1.0;
  return M;
}

double rotational_period_one_determinant(double alpha, double e, EquationForm form) {
  require_alpha(alpha);
  require_in_range("e", e, 0.0, 1.0, Bound::kClosed, Bound::kClosed);
  // Re-derived symbolically and measured on the return map: e for every
  // alpha, A and m (the printed (6.65) exceeds it by 4 alpha^2 e (1-e)/((1+e)(1+alpha^2))).
  if (form == EquationForm::kCorrected) return e;
  const double a2 = alpha * alpha;
  // (6.65)
  return e * ((1.0 - e) * (3.0 * a2 - 1.0) + 2.0 * (1.0 + a2)) / ((1.0 + e) * (1.0 + a2));
}

double square_beta(double e, double amplitude_rad, int eta, int nu, EquationForm form) {
  require_positive("eta", eta);
  require_positive("nu", nu);
  if ((eta + nu) % 2 != 0)
    throw ParameterError("eta + nu", std::to_string(eta + nu), "an even number 2n");
  const double h = eta, v = nu;
  // (6.67): 2 n pi / ((2m-1)(2n-2m+1)) with 2n = eta + nu.
  const double root = amplitude_root(e, amplitude_rad, (h + v) * kPi / (h * v), "beta (6.67)");
  const double first = form == EquationForm::kPrinted ? (v + h) * (h - v) / (v * h)
                                                      : (v + h) * (v - h) / (2.0 * v * h);
  return first - v * h / 2.0 * root;
}

Eigen::Matrix4d square_step_jacobian(double e, double amplitude_rad, int eta, int nu,
                                     EquationForm form) {
  const double beta = square_beta(e, amplitude_rad, eta, nu, form);
  const double h = eta, v = nu, s = h + v, ratio = (1.0 - e) / (1.0 + e);
  // (2,3): (nu - eta)/(eta nu); the print drops eta from the denominator.
  const double m23_last = form == EquationForm::kPrinted ? (v - h) / v : (v - h) / (h * v);
  Eigen::Matrix4d M;  // (6.67)
  M << -2.0 * h / s - ratio * 2.0 * s / v, 1.0, -2.0 / s - ratio * 2.0 * s / (h * v),
       -ratio * s * s / (h * v),
       -e * (v - h) / s + (1.0 - e) * (2.0 * h * beta / s + (v - h) / v), (1.0 - e) * s / v,
       2.0 * e / s + (1.0 - e) * (2.0 * beta / s + m23_last), (1.0 - e) * beta,
       (v - h) * h / s, h, (v - h) / s, 0.0,
       2.0 * h / s, 0.0, 2.0 / s, 1.0;
  return M;
}

Eigen::Matrix4d square_period_two_jacobian(double e, double amplitude_rad, OrbitLabel label,
                                           EquationForm form) {
  label.validate();
  const int eta = 2 * label.m - 1, nu = 2 * label.n - 2 * label.m + 1;
  return square_step_jacobian(e, amplitude_rad, nu, eta, form) *
         square_step_jacobian(e, amplitude_rad, eta, nu, form);
}

Eigen::Matrix3d linear_map_jacobian_fd(const WedgeModel& model, const EdgeMotions& motions,
                                       const WedgeMapState& from, double R_scale, int steps,
                                       double relative_step) {
  if (steps < 1) throw std::invalid_argument("linear_map_jacobian_fd: steps must be >= 1");
  const VectorMap f = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd {
    WedgeMapState state{from.t_s, from.edge, y[0], y[1], y[2] / R_scale};
    for (int i = 0; i < steps; ++i) {
      const MapStep step = step_linear_map(model, motions, state);
      if (step.status != MapStatus::kOk)
        throw std::domain_error(std::string("linear_map_jacobian_fd: ") + to_string(step.status));
      state = step.next;
    }
    return Eigen::Vector3d(state.Vr, state.Vn, R_scale * state.R);
  };
  const Eigen::Vector3d y0(from.Vr, from.Vn, R_scale * from.R);
  const Eigen::Vector3d scale = Eigen::Vector3d::Constant(y0.cwiseAbs().maxCoeff());
  return finite_difference_jacobian(f, y0, scale, relative_step);
}

Eigen::Matrix4d rotational_step_jacobian_fd(const WedgeModel& model, const EdgeMotions& motions,
                                            const WedgeMapState& from, const WedgeMapState& to,
                                            double omega_radps, double relative_step) {
  const double w = omega_radps, g = model.g_mps2;
  const Eigen::Vector4d unit(w / g, w / g, w * w / (kPi * g), w);  // (6.63)
  const VectorMap f = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    const WedgeMapState state{from.t_s + x[3] / unit[3], from.edge, x[0] / unit[0],
                              x[1] / unit[1], x[2] / unit[2]};
    const MapStep step = step_rotational_map(model, motions, state);
    if (step.status != MapStatus::kOk)
      throw std::domain_error(std::string("rotational_step_jacobian_fd: ") +
                              to_string(step.status));
    return Eigen::Vector4d(step.next.Vr * unit[0], step.next.Vn * unit[1],
                           step.next.R * unit[2], (step.next.t_s - to.t_s) * unit[3]);
  };
  const Eigen::Vector4d x0(from.Vr * unit[0], from.Vn * unit[1], from.R * unit[2], 0.0);
  // Steps relative to the orbit's own scale, as OrbitReturnMap::jacobian does,
  // so that Vr = 0 and the time origin get steps of the same size.
  const Eigen::Vector4d scale = Eigen::Vector4d::Constant(x0.head<3>().cwiseAbs().maxCoeff());
  return finite_difference_jacobian(f, x0, scale, relative_step);
}

}  // namespace wiper::analytic

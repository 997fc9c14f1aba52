#include "controllers/wiper_observer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wiper::controllers {

WiperObserver::WiperObserver(const PlantConstants& constants)
    : constants_(constants), alpha_(std::tan(constants.theta_rad)), a2_(alpha_ * alpha_) {}

bool WiperObserver::plausible(const WiperEstimate& s) {
  return std::isfinite(s.t_s) && std::isfinite(s.Vr) && std::isfinite(s.Vn) &&
         std::isfinite(s.R) && s.Vn > 0.0 && s.R > 0.0;
}

WiperFlight WiperObserver::predict(const WiperEstimate& s) const {
  WiperFlight flight;
  if (!plausible(s)) return flight;
  const double g = constants_.g_mps2;
  const double b = (2.0 * s.Vr + (a2_ - 1.0) * s.Vn) / (1.0 + a2_);
  const double discriminant = b * b + 4.0 * g * s.R / (1.0 + a2_);
  if (!(discriminant >= 0.0)) return flight;
  flight.Vn_before = std::sqrt(discriminant);            // (6.2)
  flight.Vr_before = s.Vn - s.Vr - flight.Vn_before;     // (6.2)
  flight.time_s = (flight.Vn_before + b) / g;            // (6.5), (7.4)
  flight.R_next = s.R + (s.Vr * s.Vr - flight.Vr_before * flight.Vr_before) / (2.0 * g) +
                  a2_ * (s.Vn * s.Vn - flight.Vn_before * flight.Vn_before) / (2.0 * g);  // (7.7)
  // The alternating map needs the other arm first: the puck is back on the arm
  // it left after 2 Vn/g.
  flight.ok = flight.time_s > 0.0 && flight.time_s < 2.0 * s.Vn / g && flight.R_next > 0.0;
  return flight;
}

WiperEstimate WiperObserver::update(const WiperEstimate& p, const WiperImpactInput& next) const {
  const double e = constants_.restitution, g = constants_.g_mps2, a = alpha_;
  const double dt = next.t_s - p.t_s;  // the measured flight injected in the model
  const double c2 = (1.0 - a2_) / (1.0 + a2_);
  // (7.3), the flight in the fixed wedge with the measured time: the velocity
  // before the impact in the next arm's frame (normal component toward it)...
  const double Vr_minus = c2 * p.Vr + 2.0 * a2_ / (1.0 + a2_) * p.Vn - g * dt;
  const double Vn_minus = -2.0 / (1.0 + a2_) * p.Vr + c2 * p.Vn + g * dt;
  // ...and the impact radius R[k] = (1 + alpha^2)/(4g) (Vn^2 - (Vn - g dt)^2).
  const double R = (1.0 + a2_) / (4.0 * g) * (p.Vn * p.Vn - (p.Vn - g * dt) * (p.Vn - g * dt));
  // The impact rule (6.59) on the arm rotated by mu: J(mu) (6.61) applied to the
  // incoming velocity (intrinsic: its normal component points into the arm,
  // hence -Vn_minus), plus the push of the arm's point at R moving at R mu_dot.
  const double c = std::cos(next.mu), s = std::sin(next.mu), s2 = std::sin(2.0 * next.mu);
  const double J11 = c * c - e * s * s, J12 = 0.5 * a * (1.0 + e) * s2;
  const double J21 = 0.5 * (1.0 + e) / a * s2, J22 = s * s - e * c * c;
  const double push = (1.0 + e) / a * R * next.mu_dot;
  WiperEstimate estimate;
  estimate.t_s = next.t_s;
  estimate.arm = next.arm;
  estimate.Vr = J11 * Vr_minus - J12 * Vn_minus - a * s * push;
  estimate.Vn = J21 * Vr_minus - J22 * Vn_minus + c * push;
  estimate.R = R;
  return estimate;
}

WiperEstimate WiperObserver::propagate(double Vr, double Vn,
                                       const std::vector<WiperImpactInput>& window,
                                       std::vector<double>& residuals) const {
  WiperEstimate s{window[0].t_s, window[0].arm, Vr, Vn, 0.0};
  for (size_t i = 1; i < window.size(); ++i) {
    if (i >= 2) {  // s now carries R: the flight it predicts is a check
      const WiperFlight flight = predict(s);
      residuals.push_back(flight.ok ? flight.time_s - (window[i].t_s - window[i - 1].t_s)
                                    : std::numeric_limits<double>::quiet_NaN());
    }
    s = update(s, window[i]);
  }
  return s;
}

WiperFit WiperObserver::fit(const std::vector<WiperImpactInput>& window) const {
  WiperFit result;
  if (window.size() < 4) return result;
  // First guess: the symmetric orbit with the first flight, (6.55) with
  // pi/omega replaced by that flight.
  double x[2] = {0.0, (1.0 + a2_) / (2.0 * a2_) * constants_.g_mps2 * (window[1].t_s - window[0].t_s)};
  std::vector<double> r, column[2];
  for (int iteration = 0; iteration < 30; ++iteration) {
    r.clear();
    propagate(x[0], x[1], window, r);
    // Gauss-Newton, forward-difference Jacobian: solve (J'J) dx = -J'r.
    for (int j = 0; j < 2; ++j) {
      const double h = 1e-7 * std::max(1.0, std::abs(x[j]));
      column[j].clear();
      propagate(j == 0 ? x[0] + h : x[0], j == 1 ? x[1] + h : x[1], window, column[j]);
      for (size_t i = 0; i < r.size(); ++i) column[j][i] = (column[j][i] - r[i]) / h;
    }
    double JtJ[2][2] = {{0, 0}, {0, 0}}, Jtr[2] = {0, 0};
    for (size_t i = 0; i < r.size(); ++i)
      for (int j = 0; j < 2; ++j) {
        Jtr[j] += column[j][i] * r[i];
        for (int l = 0; l < 2; ++l) JtJ[j][l] += column[j][i] * column[l][i];
      }
    const double det = JtJ[0][0] * JtJ[1][1] - JtJ[0][1] * JtJ[1][0];
    if (!std::isfinite(det) || det == 0.0) return result;
    const double dx0 = -(JtJ[1][1] * Jtr[0] - JtJ[0][1] * Jtr[1]) / det;
    const double dx1 = -(JtJ[0][0] * Jtr[1] - JtJ[1][0] * Jtr[0]) / det;
    x[0] += dx0;
    x[1] += dx1;
    if (!std::isfinite(x[0]) || !std::isfinite(x[1])) return result;
    if (std::abs(dx0) + std::abs(dx1) < 1e-12 * (1.0 + std::abs(x[1]))) break;
  }
  r.clear();
  result.estimate = propagate(x[0], x[1], window, r);
  for (double value : r)
    result.residual_s = std::isfinite(value) ? std::max(result.residual_s, std::abs(value))
                                             : std::numeric_limits<double>::infinity();
  result.ok = std::isfinite(result.residual_s) && x[1] > 0.0 && plausible(result.estimate) &&
              predict(result.estimate).ok;
  return result;
}

}  // namespace wiper::controllers

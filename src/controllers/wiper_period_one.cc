#include "controllers/wiper_period_one.h"

#include <algorithm>
#include <cmath>

#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::controllers {

double wiper_minimum_amplitude_rad(const PlantConstants& c) {
  const double e = c.restitution, alpha = std::tan(c.theta_rad);
  return (1.0 - e) / (1.0 + e) * 2.0 * alpha / kPi;  // (6.58) with the argument = 1, m = 1
}

double wiper_gamma_dyn(const PlantConstants& c) {
  const double e = c.restitution;
  return -e * e / ((1.0 + e) * (1.0 + e)) * c.g_mps2;  // (4.21)
}

double wiper_gamma_dyn_amplitude_rad(const PlantConstants& c) {
  const double alpha = std::tan(c.theta_rad), a2 = alpha * alpha;
  // R* omega^2 from (6.57): (1 + alpha^2) pi^2 g/(4 alpha^2), whatever omega.
  const double R_omega2 = (1.0 + a2) * kPi * kPi * c.g_mps2 / (4.0 * a2);
  const double A_sin = std::abs(wiper_gamma_dyn(c)) * alpha / R_omega2;
  return std::hypot(wiper_minimum_amplitude_rad(c), A_sin);
}

WiperPeriodOne wiper_period_one(const PlantConstants& c, double omega_radps,
                                double amplitude_rad) {
  const double minimum = wiper_minimum_amplitude_rad(c);
  if (!(amplitude_rad >= minimum))
    throw ParameterError("amplitude_deg", format_number(rad_to_deg(amplitude_rad)) + " deg",
                         ">= " + format_number(rad_to_deg(minimum)) + " deg",
                         "below the physical minimum of (6.58) for the estimated e and theta");
  WiperPeriodOne orbit;
  const double e = c.restitution, g = c.g_mps2;
  orbit.alpha = std::tan(c.theta_rad);
  const double a2 = orbit.alpha * orbit.alpha;
  orbit.omega_radps = omega_radps;
  orbit.amplitude_rad = amplitude_rad;
  orbit.flight_s = kPi / omega_radps;
  orbit.Vn = (1.0 + a2) / a2 * kPi * g / (2.0 * omega_radps);                       // (6.55)
  orbit.R = (1.0 + a2) / (4.0 * a2) * orbit.flight_s * orbit.flight_s * g;          // (6.57)
  orbit.S_dot = (1.0 - e) / (1.0 + e) * orbit.Vn;                                   // (6.24)
  orbit.mu_dot = orbit.alpha * orbit.S_dot / orbit.R;
  orbit.phase_rad = std::acos(std::min(1.0, minimum / amplitude_rad));              // (6.58)
  orbit.impact_acceleration = -orbit.R * amplitude_rad * omega_radps * omega_radps *
                              std::sin(orbit.phase_rad) / orbit.alpha;
  return orbit;
}

ArmSetpoint WiperSinusoid::at(double t_s, const WiperPeriodOne& orbit) const {
  const double A = orbit.amplitude_rad * factor, w = orbit.omega_radps;
  const double psi = w * (t_s - anchor_s) + orbit.phase_rad;
  return {A * (std::sin(psi) - std::sin(orbit.phase_rad)), A * w * std::cos(psi),
          -A * w * w * std::sin(psi)};
}

WiperSinusoid wiper_open_loop_sinusoid(int arm, const WiperPeriodOne& orbit) {
  // (6.62) intrinsic: right A (sin(omega t) - sin(phi*)), left A (sin(omega t + pi) - sin(phi*)).
  const double shift = arm == 0 ? 0.0 : kPi;
  return {(orbit.phase_rad - shift) / orbit.omega_radps, 1.0};
}

}  // namespace wiper::controllers

#include "analytic/motion.h"

#include <cmath>
#include <limits>

#include "core/units.h"

namespace wiper::analytic {

SinusoidalMotion::SinusoidalMotion(double amplitude, double omega_radps, double phase_rad,
                                   double offset)
    : amplitude_(amplitude), omega_(omega_radps), phase_(phase_rad), offset_(offset) {}

MotionSample SinusoidalMotion::at(double t_s) const {
  const double angle = omega_ * t_s + phase_;
  const double sine = std::sin(angle);
  const double cosine = std::cos(angle);
  return {offset_ + amplitude_ * sine, amplitude_ * omega_ * cosine,
          -amplitude_ * omega_ * omega_ * sine};
}

double SinusoidalMotion::sampling_step_s() const {
  if (omega_ == 0.0 || amplitude_ == 0.0) return std::numeric_limits<double>::infinity();
  // 64 samples a period: the sine is then within 0.1% of its local quadratic.
  return 2.0 * kPi / std::abs(omega_) / 64.0;
}

double FixedMotion::sampling_step_s() const { return std::numeric_limits<double>::infinity(); }

MotionSample QuadraticMotion::at(double t_s) const {
  const double tau = t_s - t0_;
  return {position_ + velocity_ * tau + 0.5 * acceleration_ * tau * tau,
          velocity_ + acceleration_ * tau, acceleration_};
}

// A quadratic is sampled exactly by its own Taylor expansion: no step limit.
double QuadraticMotion::sampling_step_s() const { return std::numeric_limits<double>::infinity(); }

double ConstantRateMotion::sampling_step_s() const {
  return std::numeric_limits<double>::infinity();
}

}  // namespace wiper::analytic

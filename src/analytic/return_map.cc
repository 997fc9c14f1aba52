#include "analytic/return_map.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/units.h"

namespace wiper::analytic {

OrbitReturnMap::OrbitReturnMap(const WedgeModel& model, const SinusoidalOrbit& orbit, int steps)
    : model_(model),
      orbit_(orbit),
      steps_(steps),
      right_(orbit.amplitude, orbit.kinematics.omega_radps, 0.0,
             -orbit.amplitude * std::sin(orbit.phase_right_rad)),
      left_(-orbit.amplitude, orbit.kinematics.omega_radps, 0.0,
            orbit.amplitude * std::sin(orbit.phase_left_rad)),
      motions_{&right_, &left_},
      t_star_(orbit.phase_right_rad / orbit.kinematics.omega_radps),
      shift_s_(0.0) {
  const OrbitKinematics& kin = orbit.kinematics;
  if (steps == 1) {
    if (!kin.label.is_period_one() || std::abs(kin.rho - 1.0) > 1e-12)
      throw std::logic_error("a one-step return map needs a symmetric period-one orbit");
    shift_s_ = kin.flight_right_s;
  } else if (steps == 2) {
    shift_s_ = kin.flight_right_s + kin.flight_left_s;
  } else {
    throw std::logic_error("return maps take one or two steps");
  }
}

WedgeMapState OrbitReturnMap::to_state(const Eigen::Vector4d& x) const {
  const double w = orbit_.kinematics.omega_radps, g = model_.g_mps2;
  return {t_star_ + x[3] / w, Edge::kRight, x[0] * g / w, x[1] * g / w, x[2] * kPi * g / (w * w)};
}

Eigen::Vector4d OrbitReturnMap::from_state(const WedgeMapState& state) const {
  const double w = orbit_.kinematics.omega_radps, g = model_.g_mps2;
  return {state.Vr * w / g, state.Vn * w / g, state.R * w * w / (kPi * g),
          w * (state.t_s - t_star_)};
}

Eigen::Vector4d OrbitReturnMap::fixed_point() const { return from_state(orbit_state_right(orbit_)); }

OrbitReturnMap::Result OrbitReturnMap::apply(const Eigen::Vector4d& x) const {
  WedgeMapState state = to_state(x);
  for (int i = 0; i < steps_; ++i) {
    const MapStep step = orbit_.actuation == Actuation::kRotational
                             ? step_rotational_map(model_, motions_, state)
                             : step_linear_map(model_, motions_, state);
    if (step.status != MapStatus::kOk) return {step.status, x};
    state = step.next;
  }
  // Back to the right edge and the reference instant (by symmetry for one step).
  state.t_s -= shift_s_;
  state.edge = Edge::kRight;
  return {MapStatus::kOk, from_state(state)};
}

Eigen::Matrix4d OrbitReturnMap::jacobian(double relative_step) const {
  const Eigen::Vector4d x0 = fixed_point();
  // Perturbations relative to the orbit's own scale, so that Vr = 0 and the
  // phase origin get steps of the same size as the other coordinates.
  const double scale = x0.head<3>().cwiseAbs().maxCoeff();
  const Eigen::Vector4d scales = Eigen::Vector4d::Constant(scale);
  // A perturbed puck that leaves the map's domain has no derivative to offer:
  // the Jacobian is then undefined (NaN), never built from a stale state.
  const VectorMap f = [this](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    const Result result = apply(Eigen::Vector4d(x));
    if (result.status != MapStatus::kOk)
      return Eigen::Vector4d::Constant(std::numeric_limits<double>::quiet_NaN());
    return result.x;
  };
  return finite_difference_jacobian(f, x0, scales, relative_step);
}

int orbit_return_steps(const SinusoidalOrbit& orbit) {
  return orbit.kinematics.label.is_period_one() && std::abs(orbit.kinematics.rho - 1.0) < 1e-12
             ? 1
             : 2;
}

Spectrum orbit_spectrum(const WedgeModel& model, const SinusoidalOrbit& orbit) {
  return analyse_spectrum(OrbitReturnMap(model, orbit, orbit_return_steps(orbit)).jacobian());
}

}  // namespace wiper::analytic

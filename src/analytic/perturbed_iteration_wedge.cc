// The wedge maps B (6.3) and B~ (6.60) iterated return by return from the
// orbit's perturbed fixed point.

#include <cmath>

#include "analytic/perturbed_iteration.h"
#include "analytic/return_map.h"
#include "core/units.h"

namespace wiper::analytic {

IterationOutcome iterate_wedge(const IterationRequest& request) {
  const ModelParameters& options = request.model;
  const WedgeModel model = options.wedge_model();
  const Actuation actuation =
      options.kind == ModelKind::kRotational ? Actuation::kRotational : Actuation::kLinear;
  const SinusoidalOrbit orbit = sinusoidal_orbit(model, actuation, options.label(),
                                                 options.amplitude(), options.omega_radps,
                                                 options.rho);
  const bool symmetric = options.label().is_period_one() && orbit.kinematics.rho == 1.0;
  const OrbitReturnMap map(model, orbit, symmetric ? 1 : 2);
  const Eigen::Vector4d fixed = map.fixed_point();
  const double scale = fixed.head<3>().cwiseAbs().maxCoeff();
  Eigen::Vector4d x = fixed + Eigen::Vector4d::Constant(request.perturbation * scale);

  IterationOutcome outcome;
  IterationTable& table = outcome.impacts;
  table.columns = {"return", "t_s", "Vr_mps", "Vn_mps", "R_m", "phase_deg", "error"};
  outcome.spectral_radius =
      map.jacobian().allFinite() ? analyse_spectrum(map.jacobian()).spectral_radius : NAN;
  std::vector<double> errors;
  for (int k = 0; k <= request.returns; ++k) {
    const WedgeMapState state = map.to_state(x);
    const double error = (x - fixed).norm() / scale;
    errors.push_back(error);
    // The time of the k-th return, measured on the orbit's own clock.
    const double period = symmetric ? orbit.kinematics.flight_right_s
                                    : orbit.kinematics.flight_right_s + orbit.kinematics.flight_left_s;
    table.add_row().add(k).add(state.t_s + k * period).add(state.Vr).add(state.Vn).add(state.R)
        .add(rad_to_deg(x[3])).add(error);
    if (k == request.returns) break;
    const auto result = map.apply(x);
    if (result.status != MapStatus::kOk) {
      outcome.lost_reason = std::string("the puck left the map's domain after return ") +
                            std::to_string(k) + ": " + to_string(result.status);
      break;
    }
    x = result.x;
  }
  outcome.initial_error = errors.front();
  outcome.final_error = errors.back();
  outcome.observed_rate = contraction_rate(errors);
  outcome.returns_done = static_cast<int>(errors.size()) - 1;
  outcome.steps_per_return = symmetric ? 1 : 2;
  return outcome;
}

}  // namespace wiper::analytic

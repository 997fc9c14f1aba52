#include "analytic/planar_orbit.h"

#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "analytic/planar_projection.h"
#include "analytic/planar_saltation.h"
#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::analytic {

namespace {

double return_shift_s(const SinusoidalOrbit& orbit, int steps) {
  const OrbitKinematics& kin = orbit.kinematics;
  return steps == 1 ? kin.flight_right_s : kin.flight_right_s + kin.flight_left_s;
}

int steps_for(const SinusoidalOrbit& orbit) {
  const OrbitKinematics& kin = orbit.kinematics;
  return kin.label.is_period_one() && std::abs(kin.rho - 1.0) < 1e-12 ? 1 : 2;
}

std::string degrees(double radians) { return format_number(rad_to_deg(radians)) + " deg"; }

}  // namespace

const char* to_string(PlanarJacobian method) {
  return method == PlanarJacobian::kSaltation ? "saltation" : "differences";
}

PlanarReturnMap::PlanarReturnMap(const PlanarModel& model, const SinusoidalOrbit& map_orbit,
                                 const PlanarSearch& search)
    : model_(model),
      map_(wedge_model_of(model), map_orbit, steps_for(map_orbit)),
      search_(search),
      shift_s_(return_shift_s(map_orbit, steps_for(map_orbit))),
      omega_(map_orbit.kinematics.omega_radps) {
  model_.validate();
}

double PlanarReturnMap::scale() const {
  return map_.fixed_point().head<3>().cwiseAbs().maxCoeff();
}

PlanarReturnMap::Trace PlanarReturnMap::trace(const Eigen::Vector4d& x) const {
  Trace trace;
  trace.x = x;
  trace.result = {false, x, {}};
  try {
    trace.start = to_planar_state(model_.geometry, map_.motions(), map_.to_state(x));
  } catch (const ParameterError& error) {
    trace.result.reason = error.what();
    return trace;
  }
  PlanarState state = trace.start;
  Edge edge = Edge::kRight;
  for (int i = 0; i < steps(); ++i) {
    trace.impacts.push_back(next_impact(model_, map_.motions(), state, search_));
    const PlanarEvent& event = trace.impacts.back();
    if (event.status != PlanarStatus::kImpact) {
      trace.result.reason = std::string(to_string(event.status)) + ": " + event.reason;
      return trace;
    }
    if (event.edge == edge) {
      trace.result.reason = std::string("hit the ") + to_string(edge) + " arm twice in a row";
      return trace;
    }
    edge = event.edge;
    state = event.state;
  }
  // Back on the right arm (after one step, by the mirror symmetry of the arms'
  // motions) and at the reference instant.
  WedgeMapState projected = to_map_state(model_.geometry, state, edge);
  projected.t_s -= shift_s_;
  projected.edge = Edge::kRight;
  trace.result = {true, map_.from_state(projected), {}};
  return trace;
}

PlanarReturnMap::Result PlanarReturnMap::apply(const Eigen::Vector4d& x) const {
  return trace(x).result;
}

Eigen::Matrix4d PlanarReturnMap::jacobian(const Eigen::Vector4d& x, PlanarJacobian method,
                                          double relative_step) const {
  return method == PlanarJacobian::kSaltation ? saltation_jacobian(x)
                                              : difference_jacobian(x, relative_step);
}

Eigen::Matrix4d PlanarReturnMap::difference_jacobian(const Eigen::Vector4d& x,
                                                     double relative_step) const {
  const VectorMap f = [this](const Eigen::VectorXd& y) -> Eigen::VectorXd {
    const Result result = apply(Eigen::Vector4d(y));
    if (!result.ok) return Eigen::Vector4d::Constant(std::numeric_limits<double>::quiet_NaN());
    return result.x;
  };
  return finite_difference_jacobian(f, x, Eigen::Vector4d::Constant(scale()), relative_step);
}

Eigen::Matrix4d PlanarReturnMap::saltation_jacobian(const Eigen::Vector4d& x) const {
  return saltation_jacobian(trace(x));
}

Eigen::Matrix4d PlanarReturnMap::saltation_jacobian(const Trace& trace) const {
  const Eigen::Matrix4d undefined =
      Eigen::Matrix4d::Constant(std::numeric_limits<double>::quiet_NaN());
  if (!trace.result.ok) return undefined;
  // The section's coordinates (6.63) against the map state (Vr, Vn, R, t):
  // x = (w/g Vr, w/g Vn, w^2/(pi g) R, w (t - t*)), a diagonal scaling.
  const double w = omega_, g = model_.g_mps2;
  const Eigen::Vector4d to_physical(g / w, g / w, kPi * g / (w * w), 1.0 / w);
  Eigen::Matrix<double, 5, 4> chain =
      to_planar_state_jacobian(model_.geometry, map_.motions(), map_.to_state(trace.x)) *
      to_physical.asDiagonal();
  double t = trace.start.t_s;
  for (const PlanarEvent& impact : trace.impacts) {
    ExtendedMatrix step;
    try {
      step = impact_saltation(model_, map_.motions(), impact) *
             flight_jacobian(impact.state.t_s - t);
    } catch (const std::domain_error&) {
      return undefined;  // a graze: P is not differentiable there
    }
    chain = step * chain;
    t = impact.state.t_s;
  }
  try {
    chain = onto_impact_surface(model_, map_.motions(), trace.impacts.back()) * chain;
  } catch (const std::domain_error&) {
    return undefined;
  }
  // The time shift back to the reference instant is a constant: no derivative.
  const Eigen::Matrix<double, 4, 5> projection =
      to_physical.cwiseInverse().asDiagonal() *
      to_map_state_jacobian(model_.geometry, trace.impacts.back().edge);
  return projection * chain;
}

namespace {

double contact_from_pivot(const PlanarModel& model, const EdgeMotions& motions, Edge edge,
                          const PlanarState& state) {
  const EdgePose pose = edge_pose(model.geometry, motions, edge, state.t_s);
  return (state.position - model.geometry.puck_radius_m * pose.normal - pose.pivot)
      .dot(pose.direction);
}

}  // namespace

std::optional<PlanarOrbitImpacts> planar_orbit_impacts(const PlanarReturnMap& map,
                                                       const SinusoidalOrbit& map_orbit,
                                                       const Eigen::Vector4d& x) {
  const PlanarReturnMap::Trace trace = map.trace(x);
  if (!trace.result.ok) return std::nullopt;
  const PlanarEvent& left = trace.impacts.front();  // a return starts on the right arm
  const EdgeMotions& motions = map.map().motions();
  PlanarOrbitImpacts impacts;
  impacts.time_s[0] = trace.start.t_s;
  impacts.time_s[1] = left.state.t_s;
  impacts.map_time_s[0] = map.map().to_state(map.map_fixed_point()).t_s;
  impacts.map_time_s[1] = impacts.map_time_s[0] + map_orbit.kinematics.flight_right_s;
  impacts.contact_m[0] = contact_from_pivot(map.model(), motions, Edge::kRight, trace.start);
  impacts.contact_m[1] = contact_from_pivot(map.model(), motions, Edge::kLeft, left.state);
  impacts.pattern_s = map_orbit.kinematics.flight_right_s + map_orbit.kinematics.flight_left_s;
  return impacts;
}

std::optional<PlanarFixedPoint> planar_newton(const PlanarReturnMap& map,
                                              const Eigen::Vector4d& start,
                                              const PlanarNewtonSettings& settings,
                                              std::string* failure) {
  const auto fail = [&](const std::string& why) -> std::optional<PlanarFixedPoint> {
    if (failure) *failure = why;
    return std::nullopt;
  };
  const double scale = map.scale();
  Eigen::Vector4d x = start;
  // The current point's return with its impacts: the closed-form Jacobian
  // comes from the same return as the image, at no further cost.
  PlanarReturnMap::Trace current = map.trace(x);
  if (!current.result.ok) return fail("the puck is lost from the start: " + current.result.reason);
  double residual = (current.result.x - x).norm() / scale;
  for (int iteration = 0;; ++iteration) {
    const PlanarReturnMap::Result& image = current.result;
    const Eigen::Matrix4d jacobian = settings.jacobian == PlanarJacobian::kSaltation
                                         ? map.saltation_jacobian(current)
                                         : map.difference_jacobian(x, settings.jacobian_step);
    if (residual <= settings.residual_tolerance) {
      if (!jacobian.allFinite()) return fail("a perturbed return is lost at the fixed point");
      PlanarFixedPoint fixed;
      fixed.x = x;
      fixed.map_x = map.map_fixed_point();
      fixed.jacobian = jacobian;
      fixed.spectrum = analyse_spectrum(jacobian);
      fixed.iterations = iteration;
      fixed.residual = residual;
      fixed.steps = map.steps();
      return fixed;
    }
    if (iteration == settings.max_iterations) {
      std::ostringstream out;
      out << "no convergence in " << settings.max_iterations << " Newton steps (residual "
          << residual << ")";
      return fail(out.str());
    }
    if (!jacobian.allFinite()) return fail("a perturbed return is lost during Newton's method");
    const Eigen::Matrix4d system = jacobian - Eigen::Matrix4d::Identity();
    const Eigen::Vector4d step = system.fullPivLu().solve(x - image.x);
    if (!step.allFinite()) return fail("singular Newton system (an eigenvalue 1)");
    // Backtracking: accept the first fraction of the step that lowers the residual.
    bool accepted = false;
    for (double fraction = 1.0; fraction > 1.0 / 64.0; fraction *= 0.5) {
      const Eigen::Vector4d trial = x + fraction * step;
      PlanarReturnMap::Trace trial_trace = map.trace(trial);
      if (!trial_trace.result.ok) continue;
      const double trial_residual = (trial_trace.result.x - trial).norm() / scale;
      if (trial_residual < residual) {
        x = trial;
        current = std::move(trial_trace);
        residual = trial_residual;
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      std::ostringstream out;
      out << "Newton stalled at residual " << residual << " after " << iteration << " steps";
      return fail(out.str());
    }
  }
}

PlanarFixedPoint planar_fixed_point(const PlanarModel& model, OrbitLabel label,
                                    double amplitude_rad, double omega_radps,
                                    std::optional<double> rho,
                                    const PlanarNewtonSettings& settings) {
  const WedgeModel wedge = wedge_model_of(model);
  const auto solve_at = [&](double amplitude, const std::optional<Eigen::Vector4d>& offset,
                            std::string* why) -> std::optional<PlanarFixedPoint> {
    SinusoidalOrbit orbit;
    try {
      orbit = sinusoidal_orbit(wedge, Actuation::kRotational, label, amplitude, omega_radps, rho);
    } catch (const ParameterError& error) {
      *why = std::string("no B~ orbit to start from: ") + error.what();
      return std::nullopt;
    }
    const PlanarReturnMap map(model, orbit);
    const Eigen::Vector4d start = map.map_fixed_point() + offset.value_or(Eigen::Vector4d::Zero());
    return planar_newton(map, start, settings, why);
  };
  // B~'s orbit must exist at the request: its arms' motions are the actuation.
  sinusoidal_orbit(wedge, Actuation::kRotational, label, amplitude_rad, omega_radps, rho);
  std::string direct_failure;
  if (auto direct = solve_at(amplitude_rad, std::nullopt, &direct_failure)) return *direct;

  // Continuation: find a smaller amplitude where the direct solve works, then
  // walk up to the request, each start offset from B~ as the last solution was.
  double lower = 0.0;
  if (label.is_period_one() || rho) {
    lower = minimum_amplitude(wedge, Actuation::kRotational, label, omega_radps, rho.value_or(1.0));
  } else if (const auto limit =
                 phase_relation_existence_limit(wedge, Actuation::kRotational, label, omega_radps)) {
    lower = limit->amplitude;
  }
  constexpr int kSeeds = 8;
  std::optional<PlanarFixedPoint> last;
  double reached = 0.0;
  std::string why;
  for (int j = kSeeds - 1; j >= 1 && !last; --j) {
    reached = lower + (amplitude_rad - lower) * j / kSeeds;
    last = solve_at(reached, std::nullopt, &why);
  }
  std::string continuation_failure = "no seed amplitude between " + degrees(lower) + " and " +
                                     degrees(amplitude_rad) + " converged either";
  if (last) {
    std::vector<double> path{reached};
    double step = (amplitude_rad - reached) / 4.0;
    const double smallest_step = 1e-4 * (amplitude_rad - lower);
    while (last && reached < amplitude_rad) {
      const double next = std::min(reached + step, amplitude_rad);
      auto solved = solve_at(next, last->x - last->map_x, &why);
      if (solved) {
        reached = next;
        last = solved;
        path.push_back(next);
        step *= 1.5;
        continue;
      }
      step *= 0.5;
      if (step < smallest_step) break;
    }
    if (reached >= amplitude_rad) {
      last->continuation = path;
      return *last;
    }
    continuation_failure = "continuation from " + degrees(path.front()) + " stopped at " +
                           degrees(reached) + " (" + why + ")";
  }
  throw ParameterError("amplitude_deg", degrees(amplitude_rad),
                       "an amplitude at which the exact planar model has a periodic orbit",
                       "Newton on the exact return map did not converge from B~'s fixed point (" +
                           direct_failure + "); " + continuation_failure);
}

}  // namespace wiper::analytic

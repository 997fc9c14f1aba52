#include "wiper_module/wedge_steps.h"

#include <pybind11/eigen.h>

#include "analytic/return_map.h"
#include "analytic/wedge_map.h"
#include "analytic/wedge_orbits.h"
#include "core/parameter_error.h"
#include "wiper_module/lost_error.h"

namespace py = pybind11;

namespace wiper::python {

namespace {

using namespace analytic;

struct WedgeSetup {
  WedgeModel model;
  SinusoidalOrbit orbit;
};

WedgeSetup wedge_setup(const ModelParameters& parameters) {
  if (parameters.kind != ModelKind::kRotational && parameters.kind != ModelKind::kLinear)
    throw ParameterError("model", to_string(parameters.kind), "rotational or linear",
                         "one impact of the wedge maps B~ (6.60) and B (6.3)");
  WedgeSetup setup;
  setup.model = parameters.wedge_model();
  const Actuation actuation =
      parameters.kind == ModelKind::kRotational ? Actuation::kRotational : Actuation::kLinear;
  setup.orbit = sinusoidal_orbit(setup.model, actuation, parameters.label(),
                                 parameters.amplitude(), parameters.omega_radps, parameters.rho);
  return setup;
}

Eigen::Vector4d vector_of(const WedgeMapState& state) {
  return {state.t_s, state.Vr, state.Vn, state.R};
}

}  // namespace

py::dict wedge_map_step(const ModelParameters& parameters, const Eigen::Vector4d& state,
                        const std::string& edge) {
  const WedgeSetup setup = wedge_setup(parameters);
  if (edge != "right" && edge != "left") throw ParameterError("edge", edge, "right or left");
  // The orbit's return map, for its edge motions (6.62) only.
  const OrbitReturnMap map(setup.model, setup.orbit, 2);
  const WedgeMapState start{state[0], edge == "right" ? Edge::kRight : Edge::kLeft, state[1],
                            state[2], state[3]};
  const MapStep step = parameters.kind == ModelKind::kRotational
                           ? step_rotational_map(setup.model, map.motions(), start)
                           : step_linear_map(setup.model, map.motions(), start);
  if (step.status != MapStatus::kOk)
    throw LostError(std::string("the puck left the map's domain: ") + to_string(step.status));
  py::dict dict;
  dict["state"] = vector_of(step.next);
  dict["edge"] = to_string(step.next.edge);
  return dict;
}

py::dict wedge_orbit_states(const ModelParameters& parameters) {
  const WedgeSetup setup = wedge_setup(parameters);
  py::dict dict;
  dict["right"] = vector_of(orbit_state_right(setup.orbit));
  dict["left"] = vector_of(orbit_state_left(setup.orbit));
  return dict;
}

}  // namespace wiper::python

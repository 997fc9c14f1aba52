#pragma once
// One impact of the wedge maps, B (6.3) or B~ (6.60), on the physical state
// (t_s, Vr, Vn, R) of analytic/wedge_model.h (Vr = v_r / cos(theta), Vn =
// v_n / sin(theta), R = r / cos(theta), intrinsic to the edge just left), the
// edges on the sinusoidal motions (6.62) of the orbit that the keywords name:
// the module's map_step() and orbit_states().

#include <pybind11/pybind11.h>

#include <Eigen/Dense>
#include <string>

#include "analytic/model_parameters.h"

namespace wiper::python {

// {"state": the state after the next impact, "edge": the edge it is on}.
pybind11::dict wedge_map_step(const analytic::ModelParameters& parameters,
                              const Eigen::Vector4d& state, const std::string& edge);

// {"right": the orbit's state after its right impact, "left": after its left one}.
pybind11::dict wedge_orbit_states(const analytic::ModelParameters& parameters);

}  // namespace wiper::python

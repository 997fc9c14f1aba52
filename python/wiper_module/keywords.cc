#include "wiper_module/keywords.h"

#include <algorithm>
#include <optional>

namespace py = pybind11;

namespace wiper::python {

namespace {

template <typename T>
T value_of(const py::handle& value, const std::string& name, const char* function,
           const char* expected) {
  try {
    return py::cast<T>(value);
  } catch (const py::cast_error&) {
    throw py::type_error(std::string(function) + "(): " + name + " must be " + expected +
                         ", not " + std::string(py::str(py::type::of(value).attr("__name__"))));
  }
}

}  // namespace

analytic::ModelParameters model_parameters(const std::string& model, const py::kwargs& keywords,
                                           const char* function,
                                           const std::vector<std::string>& also_allowed) {
  analytic::ModelParameters parameters;
  parameters.kind = analytic::model_kind_named(model);
  for (const auto& [key, value] : keywords) {
    const std::string name = py::cast<std::string>(key);
    auto real = [&] { return value_of<double>(value, name, function, "a number"); };
    auto optional_real = [&]() -> std::optional<double> {
      if (value.is_none()) return std::nullopt;
      return real();
    };
    auto integer = [&] { return value_of<int>(value, name, function, "an integer"); };
    if (name == "theta_deg") parameters.theta_deg = real();
    else if (name == "e") parameters.restitution = real();
    else if (name == "incline_deg") parameters.incline_deg = real();
    else if (name == "g") parameters.g_mps2 = optional_real();
    else if (name == "n") parameters.n = integer();
    else if (name == "m") parameters.m = integer();
    else if (name == "amplitude_deg") parameters.amplitude_deg = optional_real();
    else if (name == "amplitude_m") parameters.amplitude_m = optional_real();
    else if (name == "omega") parameters.omega_radps = real();
    else if (name == "rho") parameters.rho = optional_real();
    else if (name == "pivot_separation_m") parameters.pivot_separation_m = real();
    else if (name == "puck_radius_m") parameters.puck_radius_m = real();
    else if (name == "arm_length_m") parameters.arm_length_m = real();
    else if (std::find(also_allowed.begin(), also_allowed.end(), name) == also_allowed.end())
      throw py::type_error(std::string(function) + "() got an unexpected keyword argument '" +
                           name + "'");
  }
  return parameters;
}

std::string model_keywords_doc() {
  const analytic::ModelParameters d;
  auto number = [](double value) { return std::string(py::str(py::float_(value))); };
  return "model: 'rotational' (Wiper, map B~ (6.60)), 'linear' (parallel edges, map B (6.3)),\n"
         "    'ball' (exact 1D bouncing ball (3.4)-(3.6)), 'ball-map' (small-amplitude ball\n"
         "    map) or 'planar' (exact planar Wiper (5.1)-(5.2)): `wiper analytic --model`.\n"
         "Model keywords (those of `wiper analytic`, --theta-deg is theta_deg):\n"
         "  theta_deg=" + number(d.theta_deg) + "   edge angle with the vertical [deg], (0, 90)\n"
         "  e=" + number(d.restitution) + "           coefficient of restitution, [0, 1]\n"
         "  incline_deg=" + number(d.incline_deg) + " table tilt [deg]: g = 9.81 sin(incline) for the wedges\n"
         "  g=None          effective gravity [m/s^2], overrides incline_deg (ball: 9.81)\n"
         "  n=1, m=1        the orbit: n periods between impacts on one edge (6.37), the\n"
         "                  right-to-left flight of (2m-1) rho half-periods (6.44); ball: period n\n"
         "  amplitude_deg   edge rotation amplitude A [deg] (rotational, planar)\n"
         "  amplitude_m     edge or paddle amplitude [m] (linear, ball, ball-map)\n"
         "  omega=" + number(d.omega_radps) + " vibration frequency [rad/s]\n"
         "  rho=None        energy split of a period-two orbit (6.44); default from (6.52)\n"
         "  pivot_separation_m=" + number(d.pivot_separation_m) + ", puck_radius_m=" +
         number(d.puck_radius_m) + ", arm_length_m=" + number(d.arm_length_m) +
         "\n                  the planar model's geometry [m]\n";
}

}  // namespace wiper::python

// The Python module `wiper`: the thesis's analytic models (src/analytic) from
// Python, with the numbers of `wiper analytic ... --json` to the last bit (the
// same library functions compute them). docs/python.md is the tour.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

#include "analytic/fixed_point_report.h"
#include "analytic/jacobian.h"
#include "analytic/perturbed_iteration.h"
#include "core/parameter_error.h"
#include "core/version.h"
#include "wiper_module/conversions.h"
#include "wiper_module/keywords.h"
#include "wiper_module/lost_error.h"
#include "wiper_module/section_maps.h"
#include "wiper_module/wedge_steps.h"

namespace py = pybind11;

namespace wiper::python {

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

Eigen::VectorXd section_point(const Array& x, int dimension, const std::string& name,
                              const std::string& what) {
  if (x.ndim() != 1 || x.shape(0) != dimension)
    throw ParameterError(name, std::to_string(x.size()) + " values",
                         std::to_string(dimension) + " values, " + what);
  return Eigen::Map<const Eigen::VectorXd>(x.data(), dimension);
}

py::dict fixed_point(const std::string& model, const py::kwargs& keywords) {
  return report_dict(analytic::fixed_point_report(model_parameters(model, keywords, "fixed_point")));
}

py::dict iterate(const std::string& model, int returns, double perturbation,
                 const py::kwargs& keywords) {
  analytic::IterationRequest request;
  request.model = model_parameters(model, keywords, "iterate");
  request.returns = returns;
  request.perturbation = perturbation;
  return iteration_dict(request, analytic::perturbed_iteration(request));
}

Eigen::VectorXd return_map(const std::string& model, const Array& x, const py::kwargs& keywords) {
  const auto map = section_map(model_parameters(model, keywords, "return_map"));
  std::string reason;
  const auto image = map->apply(section_point(x, map->dimension(), "x", "one point of the " + model + " model's section"), reason);
  if (!image) throw LostError(reason);
  return *image;
}

py::dict iterate_map(const std::string& model, const Array& x, int count,
                     const py::kwargs& keywords) {
  require_in_range("count", count, 0, 100000000, Bound::kClosed, Bound::kClosed);
  const auto map = section_map(model_parameters(model, keywords, "iterate_map"));
  Eigen::VectorXd point = section_point(x, map->dimension(), "x", "one point of the " + model + " model's section");
  Eigen::MatrixXd states(count + 1, map->dimension());
  states.row(0) = point;
  std::string reason;
  int done = 0;
  while (done < count) {
    const auto image = map->apply(point, reason);
    if (!image) break;
    point = *image;
    states.row(++done) = point;
  }
  py::dict dict;
  dict["states"] = Eigen::MatrixXd(states.topRows(done + 1));
  dict["completed"] = done == count;
  dict["reason"] = reason;
  return dict;
}

py::dict map_step(const std::string& model, const Array& state, const std::string& edge,
                  const py::kwargs& keywords) {
  const analytic::ModelParameters parameters = model_parameters(model, keywords, "map_step");
  return wedge_map_step(parameters, section_point(state, 4, "state", "(t_s, Vr, Vn, R)"), edge);
}

py::dict orbit_states(const std::string& model, const py::kwargs& keywords) {
  return wedge_orbit_states(model_parameters(model, keywords, "orbit_states"));
}

py::dict eigenvalues(const Array& jacobian) {
  if (jacobian.ndim() != 2 || jacobian.shape(0) != jacobian.shape(1) || jacobian.shape(0) == 0) {
    std::string shape;
    for (py::ssize_t i = 0; i < jacobian.ndim(); ++i)
      shape += (i ? ", " : "") + std::to_string(jacobian.shape(i));
    if (jacobian.ndim() == 1) shape += ",";
    throw ParameterError("jacobian", "an array of shape (" + shape + ")", "a square matrix");
  }
  const auto size = static_cast<Eigen::Index>(jacobian.shape(0));
  const Eigen::MatrixXd matrix =
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          jacobian.data(), size, size);
  return spectrum_dict(analytic::analyse_spectrum(matrix));
}

constexpr const char* kModuleDoc = R"(The analytic models of R. Ronsse's thesis on impact juggling, from Python.

The bouncing ball (exact model (3.4)-(3.6) and the small-amplitude map), the
wedge-billiard maps B (6.3) and B~ (6.60), and the exact planar model of Wiper
(5.1)-(5.2): fixed points, Jacobians, eigenvalues, one-step maps and
iterations. Each function takes a model name and the keywords of
`wiper analytic` (see fixed_point.__doc__), and gives the same doubles as
`wiper analytic ... --json`; arrays are float64 numpy arrays. A value a model
refuses raises ValueError with the program's message.
)";

constexpr const char* kFixedPointDoc = R"(The fixed point of the orbit that the keywords name, its characteristic
quantities, the Jacobian of its return map, the eigenvalues and the verdict:
`wiper analytic fixed-point --json` as a dict.

  "command"      "analytic fixed-point"
  "parameters"   {name: value}: the model's resolved parameters (theta_deg, e,
                 g_mps2, n, m, omega_radps, amplitude_deg or amplitude_m, ...)
  "quantities"   {name: {"value", "unit", "equation"}} in the program's order,
                 e.g. rho (6.44)/(6.52), |Vn| after right impact (6.48), R
                 (6.51), impact phases (6.53)/(6.58); Gamma (3.7), the stable
                 window (3.17), gamma_stat (4.20) for the ball
  "eigenvalues"  complex128 array, by decreasing modulus; "moduli" their moduli
  "spectral_radius", "verdict" ("stable", "marginal" or "unstable")
  "fixed_point"  float64 array: ball, ball-map: (t_s, s_m, v_mps) after the
                 impact of the period-n orbit (3.7); rotational, linear,
                 planar: the right impact in the coordinates of (6.63),
                 (omega/g Vr, omega/g Vn, omega^2/(pi g) R, omega t - phi_right);
                 planar: the exact model's own fixed point, Newton on P(x) - x
  "jacobian"     float64 array whose eigenvalues those are: ball, ball-map:
                 one step in the scaled coordinates of (4.1), ((omega/g) dv,
                 omega dt); rotational, linear: the return map of B~ (6.60) or
                 B (6.3) (one step for a symmetric period-one orbit, two
                 otherwise; (6.63)-(6.66)); planar: that of the exact model;
                 all by central differences.

)";

constexpr const char* kIterateDoc = R"(The model iterated from its orbit's perturbed fixed point (every scaled
coordinate offset by perturbation times the state's size), as
`wiper analytic iterate --json` reports it, with the impacts it writes to
impacts.csv:

  "parameters"   {"model", "returns", "perturbation"}
  "quantities"   {name: {"value", "unit", "equation"}}: returns computed,
                 impacts per return, initial and final error, the observed
                 contraction per return beside the spectral radius of the
                 linearisation, and the planar model's steady figures
  "outcome"      "completed" or "lost"; "reason" says why (empty if completed)
  "impacts"      {column: array}, the columns of impacts.csv: int64 counts,
                 float64 numbers (NaN for an empty cell), str names.

returns in [1, 1e8], perturbation in [0, 0.5].

)";

constexpr const char* kReturnMapDoc = R"(One return of the model's map from the point x of its section (the
coordinates of fixed_point()["fixed_point"]):
  ball, ball-map: x = (t_s, s_m, v_mps) after an impact -> after the next:
      exact flight (3.4) and Newton's impact (3.5), or the small-amplitude map
      t' = t + 2 v / g, v' = e v + (1 + e) sdot(t'), paddle s = A sin(omega t) (3.7);
  rotational, linear: x in (6.63) after a right impact -> the next right
      impact of the orbit's pattern: one step of B~ (6.60) or B (6.3) for a
      symmetric period-one orbit, two otherwise, the edges on the orbit's
      sinusoidal motions (6.62);
  planar: the same coordinates through the exact planar model (5.1)-(5.2).
Raises wiper.LostError when the puck or ball leaves the model.

)";

constexpr const char* kIterateMapDoc = R"(count returns of return_map() from x: {"states": array of shape (k + 1, d),
x first, "completed": k == count, "reason": why it stopped early ("" if not)}.

)";

constexpr const char* kMapStepDoc = R"(One impact of the wedge map B (6.3) (model 'linear': flight (6.2), impact rule
(6.1)) or B~ (6.60) (model 'rotational': impact rule (6.59) on the rotated edge),
the edges on the sinusoidal motions (6.62) of the orbit the keywords name.

state = (t_s, Vr, Vn, R) after an impact on `edge` ("right" or "left"), in the
edge's intrinsic scaled variables of Section 6.2: Vr = v_r / cos(theta) along
the edge away from the vertex, Vn = v_n / sin(theta) leaving it, R = r /
cos(theta) [m/s, m/s, m]. Returns {"state": the state after the next impact,
"edge": the edge it is on}; raises wiper.LostError when the puck leaves the
map's domain (stuck, same edge, below the vertex). orbit_states() gives the
orbit's own states.

)";

constexpr const char* kOrbitStatesDoc = R"(The orbit's impact states (t_s, Vr, Vn, R), as map_step() takes them:
{"right": after the right impact at t = phi_right / omega, "left": after the
left one a flight (6.44) later}, from the kinematics (6.46)-(6.51) and the
phases (6.53)/(6.58) (rotational) or (6.24) (linear).

)";

constexpr const char* kEigenvaluesDoc = R"(The spectral verdict on a square matrix, as fixed_point() gives it:
{"eigenvalues": complex128 array by decreasing modulus, "moduli",
"spectral_radius", "verdict"}: "stable" when every eigenvalue lies strictly
inside the unit circle, "marginal" on it (within 1e-6), "unstable" outside.
)";

std::string with_keywords(const char* doc) { return std::string(doc) + model_keywords_doc(); }

}  // namespace

}  // namespace wiper::python

PYBIND11_MODULE(wiper, module) {
  using namespace wiper::python;
  module.doc() = kModuleDoc;
  module.attr("__version__") = wiper::kVersion;
  py::register_exception<LostError>(module, "LostError", PyExc_RuntimeError);
  // ParameterError is a std::invalid_argument: pybind11 raises ValueError with its message.
  static const std::string fixed_point_doc = with_keywords(kFixedPointDoc);
  static const std::string iterate_doc = with_keywords(kIterateDoc);
  static const std::string return_map_doc = with_keywords(kReturnMapDoc);
  static const std::string iterate_map_doc = with_keywords(kIterateMapDoc);
  module.def("fixed_point", &fixed_point, fixed_point_doc.c_str(), py::arg("model"));
  module.def("iterate", &iterate, iterate_doc.c_str(), py::arg("model"), py::kw_only(),
             py::arg("returns") = wiper::analytic::IterationRequest{}.returns,
             py::arg("perturbation") = wiper::analytic::IterationRequest{}.perturbation);
  module.def("return_map", &return_map, return_map_doc.c_str(), py::arg("model"), py::arg("x"));
  module.def("iterate_map", &iterate_map, iterate_map_doc.c_str(), py::arg("model"), py::arg("x"),
             py::arg("count"));
  static const std::string map_step_doc = with_keywords(kMapStepDoc);
  static const std::string orbit_states_doc = with_keywords(kOrbitStatesDoc);
  module.def("map_step", &map_step, map_step_doc.c_str(), py::arg("model"), py::arg("state"),
             py::arg("edge") = "right");
  module.def("orbit_states", &orbit_states, orbit_states_doc.c_str(), py::arg("model"));
  module.def("eigenvalues", &eigenvalues, kEigenvaluesDoc, py::arg("jacobian"));
}

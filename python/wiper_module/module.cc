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
#include "wiper_module/docstrings.h"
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

std::string section_name(const std::string& model) {
  return "one point of the " + model + " model's section";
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
  const auto image = map->apply(section_point(x, map->dimension(), "x", section_name(model)), reason);
  if (!image) throw LostError(reason);
  return *image;
}

py::dict iterate_map(const std::string& model, const Array& x, int count,
                     const py::kwargs& keywords) {
  // The states are kept: at most 1e6 of them (32 MB for four coordinates).
  require_in_range("count", count, 0, 1000000, Bound::kClosed, Bound::kClosed);
  const auto map = section_map(model_parameters(model, keywords, "iterate_map"));
  Eigen::VectorXd point = section_point(x, map->dimension(), "x", section_name(model));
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

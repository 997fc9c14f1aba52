#pragma once
// The library's results as Python objects: numbers as floats (the same
// doubles), vectors and matrices as float64 numpy arrays, eigenvalues as a
// complex128 array, named quantities as a dict in the program's order.

#include <pybind11/pybind11.h>

#include "analytic/analytic_report.h"
#include "analytic/jacobian.h"
#include "analytic/perturbed_iteration.h"

namespace wiper::python {

pybind11::dict spectrum_dict(const analytic::Spectrum& spectrum);
// {"command", "parameters", "quantities": {name: {"value", "unit", "equation"}},
//  the spectrum's keys, "fixed_point", "jacobian"}.
pybind11::dict report_dict(const analytic::AnalyticReport& report);
// The report's dict, "outcome" ("completed" or "lost"), "reason" (empty when
// completed) and "impacts": {column: array}, int64 for counts, float64 for
// numbers (NaN where impacts.csv leaves the cell empty), str for names.
pybind11::dict iteration_dict(const analytic::IterationRequest& request,
                              const analytic::IterationOutcome& outcome);

}  // namespace wiper::python

#pragma once
// The keywords of the module's functions: the options of `wiper analytic`
// (--theta-deg is theta_deg, --e is e, ...), read into the library's
// ModelParameters so that both front ends validate alike.

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "analytic/model_parameters.h"

namespace wiper::python {

// `model` and the model keywords of `keywords`; a keyword that is neither a
// model keyword nor one of `also_allowed` is a TypeError naming `function`.
// Values the model refuses raise ParameterError later, when the model is built.
analytic::ModelParameters model_parameters(const std::string& model, const pybind11::kwargs& keywords,
                                           const char* function,
                                           const std::vector<std::string>& also_allowed = {});

// The text that documents the model keywords, their units and defaults.
std::string model_keywords_doc();

}  // namespace wiper::python

#include "wiper_module/conversions.h"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>

#include <complex>
#include <string>
#include <variant>
#include <vector>

namespace py = pybind11;

namespace wiper::python {

py::dict spectrum_dict(const analytic::Spectrum& spectrum) {
  const auto count = static_cast<py::ssize_t>(spectrum.eigenvalues.size());
  py::array_t<std::complex<double>> values(count);
  py::array_t<double> moduli(count);
  for (py::ssize_t i = 0; i < count; ++i) {
    const std::complex<double> value = spectrum.eigenvalues[static_cast<size_t>(i)];
    values.mutable_at(i) = value;
    moduli.mutable_at(i) = std::abs(value);  // as the program's "abs"
  }
  py::dict dict;
  dict["eigenvalues"] = values;
  dict["moduli"] = moduli;
  dict["spectral_radius"] = spectrum.spectral_radius;
  dict["verdict"] = analytic::to_string(spectrum.verdict);
  return dict;
}

py::dict report_dict(const analytic::AnalyticReport& report) {
  py::dict dict;
  dict["command"] = report.command;
  py::dict parameters;
  for (const auto& [name, value] : report.parameters)
    std::visit([&](const auto& v) { parameters[py::str(name)] = v; }, value);
  dict["parameters"] = parameters;
  py::dict quantities;
  for (const analytic::ReportQuantity& q : report.quantities) {
    py::dict quantity;
    quantity["value"] = q.value;
    quantity["unit"] = q.unit;
    quantity["equation"] = q.equation;
    quantities[py::str(q.name)] = quantity;
  }
  dict["quantities"] = quantities;
  if (report.spectrum)
    for (const auto& [key, value] : spectrum_dict(*report.spectrum)) dict[key] = value;
  if (report.fixed_point.size() > 0) dict["fixed_point"] = report.fixed_point;
  if (report.jacobian.size() > 0) dict["jacobian"] = report.jacobian;
  return dict;
}

namespace {

// One column of the table as an array of its cells' type.
py::object column(const analytic::IterationTable& table, size_t index) {
  const size_t rows = table.rows.size();
  const analytic::TableCell* first = rows ? &table.rows.front().at(index) : nullptr;
  if (first && std::holds_alternative<std::string>(*first)) {
    py::list names;
    for (const auto& row : table.rows) names.append(std::get<std::string>(row.at(index)));
    return py::array(names);
  }
  if (first && std::holds_alternative<int>(*first)) {
    py::array_t<std::int64_t> counts(static_cast<py::ssize_t>(rows));
    for (size_t r = 0; r < rows; ++r)
      counts.mutable_at(static_cast<py::ssize_t>(r)) = std::get<int>(table.rows[r].at(index));
    return counts;
  }
  py::array_t<double> numbers(static_cast<py::ssize_t>(rows));
  for (size_t r = 0; r < rows; ++r)
    numbers.mutable_at(static_cast<py::ssize_t>(r)) = std::get<double>(table.rows[r].at(index));
  return numbers;
}

}  // namespace

py::dict iteration_dict(const analytic::IterationRequest& request,
                        const analytic::IterationOutcome& outcome) {
  py::dict dict = report_dict(analytic::iteration_report(request, outcome));
  dict["outcome"] = outcome.lost_reason.empty() ? "completed" : "lost";
  dict["reason"] = outcome.lost_reason;
  py::dict impacts;
  for (size_t i = 0; i < outcome.impacts.columns.size(); ++i)
    impacts[py::str(outcome.impacts.columns[i])] = column(outcome.impacts, i);
  dict["impacts"] = impacts;
  return dict;
}

}  // namespace wiper::python

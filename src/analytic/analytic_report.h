#pragma once
// A result of the analytic models as named numbers, built once and printed by
// each front end in its own form: the --json and tables of `wiper analytic`
// (cli/analysis_report.h) and the dictionaries of the Python module `wiper`.
// Parameters keep their type (a count prints as an integer, a length as a
// real); every quantity is a double with its unit and the thesis equation it
// comes from.

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "analytic/jacobian.h"

namespace wiper::analytic {

using ReportValue = std::variant<int, double, std::string>;

struct ReportQuantity {
  std::string name;
  double value = 0;
  std::string unit;
  std::string equation;  // "(6.48)", or empty
};

struct AnalyticReport {
  std::string command;
  std::vector<std::pair<std::string, ReportValue>> parameters;
  std::vector<ReportQuantity> quantities;
  std::optional<Spectrum> spectrum;  // eigenvalues, spectral radius and verdict
  // The fixed point and the Jacobian whose eigenvalues `spectrum` holds, in the
  // coordinates each model's report states (not printed by the program).
  Eigen::VectorXd fixed_point;
  Eigen::MatrixXd jacobian;

  void add_quantity(const std::string& name, double value, const std::string& unit,
                    const std::string& equation);
};

}  // namespace wiper::analytic

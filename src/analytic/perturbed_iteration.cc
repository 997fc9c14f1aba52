#include "analytic/perturbed_iteration.h"

#include <cmath>

#include "core/parameter_error.h"

namespace wiper::analytic {

// In place, one alternative each: a temporary variant holding a string trips
// GCC 12's -Wmaybe-uninitialized.
IterationTable::Row& IterationTable::Row::add(int value) {
  cells_.emplace_back(std::in_place_type<int>, value);
  return *this;
}
IterationTable::Row& IterationTable::Row::add(double value) {
  cells_.emplace_back(std::in_place_type<double>, value);
  return *this;
}
IterationTable::Row& IterationTable::Row::add(const char* text) {
  cells_.emplace_back(std::in_place_type<std::string>, text);
  return *this;
}

void IterationRequest::validate() const {
  require_in_range("returns", returns, 1, 100000000, Bound::kClosed, Bound::kClosed);
  require_in_range("perturbation", perturbation, 0.0, 0.5, Bound::kClosed, Bound::kClosed);
}

double contraction_rate(const std::vector<double>& errors) {
  constexpr double kRoundingLevel = 1e-11;
  size_t last = errors.size();
  while (last > 0 && !(errors[last - 1] > kRoundingLevel)) --last;
  if (last < 4) return NAN;
  const size_t end = last - 1, begin = end / 2;
  if (!(errors[begin] > 0.0)) return NAN;
  return std::pow(errors[end] / errors[begin], 1.0 / static_cast<double>(end - begin));
}

IterationOutcome perturbed_iteration(const IterationRequest& request) {
  request.validate();
  if (is_ball(request.model.kind)) return iterate_ball(request);
  if (request.model.kind == ModelKind::kPlanar) return iterate_planar(request);
  return iterate_wedge(request);
}

AnalyticReport iteration_report(const IterationRequest& request, const IterationOutcome& outcome) {
  AnalyticReport report;
  report.command = "analytic iterate";
  report.parameters = {{"model", to_string(request.model.kind)},
                       {"returns", request.returns},
                       {"perturbation", request.perturbation}};
  report.add_quantity("returns computed", outcome.returns_done, "", "");
  report.add_quantity("impacts per return", outcome.steps_per_return, "", "");
  report.add_quantity("initial error", outcome.initial_error, "relative", "");
  report.add_quantity("final error", outcome.final_error, "relative", "");
  report.add_quantity("observed contraction per return", outcome.observed_rate, "", "");
  report.add_quantity("spectral radius of the linearisation", outcome.spectral_radius, "",
                      "Jacobian by finite differences");
  for (const auto& [name, value, unit] : outcome.extra) report.add_quantity(name, value, unit, "");
  return report;
}

}  // namespace wiper::analytic
